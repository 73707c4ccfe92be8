# Dynamic stability test after ISO 7176-2 (docs/stability.md): forward stability: travelling downhill at full speed, the command released to stop at 2.5 s.
# Run the set with `wheeltwin stability --out DIR` (SIL, chair/config/chair.yaml's controller and
# limits); scored on the wheel-lift scale from the contact solve, logged at 1 kHz.
name: forward-brake-release-downhill
description: >
  forward stability: travelling downhill at full speed, the command released to stop at 2.5 s.
duration_s: 5
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: sequence
  steps:
    - {constant: {v_mps: 1.0, w_radps: 0.0, duration_s: 2.5}}
    - {constant: {v_mps: 0.0, w_radps: 0.0, duration_s: 2.5}}
controller: {type: kanayama, state_source: estimated}
deploy: {mode: sil, allow_limited: true}   # a joystick step: the runtime ramps it at its limits (status limited)
log: {rate_hz: 1000}
road:
  contact: lugre
  theta: 1.0
  slope: {angle_deg: 0, uphill_heading_deg: 180}
sweep:
  road.slope.angle_deg: [0, 3, 6, 10]
expect: {from_s: 2.0}   # scored from 0.5 s before the stop (the start from rest does not count)
