# Dynamic stability test after ISO 7176-2 (docs/stability.md): rearward stability: starting forward uphill at full command (the speed limit, 1 m/s) from rest.
# Run the set with `wheeltwin stability --out DIR` (SIL, chair/config/chair.yaml's controller and
# limits); scored on the wheel-lift scale from the contact solve, logged at 1 kHz.
name: rearward-start-uphill
description: >
  rearward stability: starting forward uphill at full command (the speed limit, 1 m/s) from rest.
duration_s: 4
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 1.0, w_radps: 0.0}
controller: {type: kanayama, state_source: estimated}
deploy: {mode: sil}
log: {rate_hz: 1000}
road:
  contact: lugre
  theta: 1.0
  slope: {angle_deg: 0, uphill_heading_deg: 0}
sweep:
  road.slope.angle_deg: [0, 3, 6, 10]
