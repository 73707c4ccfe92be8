# Dynamic stability test after ISO 7176-2 (docs/stability.md): forward stability: travelling downhill at full speed, the emergency stop pressed at 2.5 s and held.
# Run the set with `wheeltwin stability --out DIR` (SIL, chair/config/chair.yaml's controller and
# limits); scored on the wheel-lift scale from the contact solve, logged at 1 kHz.
name: forward-estop-downhill
description: >
  forward stability: travelling downhill at full speed, the emergency stop pressed at 2.5 s and held.
duration_s: 5
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 1.0, w_radps: 0.0}
controller: {type: kanayama, state_source: estimated}
deploy: {mode: sil}
log: {rate_hz: 1000}
road:
  contact: lugre
  theta: 1.0
  slope: {angle_deg: 0, uphill_heading_deg: 180}
faults:
  - {target: estop, kind: pressed, start_s: 2.5}
sweep:
  road.slope.angle_deg: [0, 3, 6, 10]
expect: {from_s: 2.0}   # scored from 0.5 s before the stop (the start from rest does not count)
