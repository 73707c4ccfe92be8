# Dynamic stability test after ISO 7176-2 (docs/stability.md): lateral stability: starting across the slope (uphill on the left), a full-speed circle (1 m/s, 1 rad/s) through every heading on the slope.
# Run the set with `wheeltwin stability --out DIR` (SIL, chair/config/chair.yaml's controller and
# limits); scored on the wheel-lift scale from the contact solve, logged at 1 kHz.
name: lateral-turn-across-slope
description: >
  lateral stability: starting across the slope (uphill on the left), a full-speed circle (1 m/s, 1 rad/s) through every heading on the slope.
duration_s: 9
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 1.0, w_radps: 1.0}
controller: {type: kanayama, state_source: estimated}
deploy: {mode: sil}
log: {rate_hz: 1000}
road:
  contact: lugre
  theta: 1.0
  slope: {angle_deg: 3, uphill_heading_deg: 90}
sweep:
  road.slope.angle_deg: [3, 6, 10]
