# Dynamic stability test after ISO 7176-2 (docs/stability.md): lateral stability: a full-speed circle on the flat (1 m/s at the 1 rad/s yaw-rate limit, radius 1 m).
# Run the set with `wheeltwin stability --out DIR` (SIL, chair/config/chair.yaml's controller and
# limits); scored on the wheel-lift scale from the contact solve, logged at 1 kHz.
name: lateral-circle-flat
description: >
  lateral stability: a full-speed circle on the flat (1 m/s at the 1 rad/s yaw-rate limit, radius 1 m).
duration_s: 9
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 1.0, w_radps: 1.0}
controller: {type: kanayama, state_source: estimated}
deploy: {mode: sil}
log: {rate_hz: 1000}
road:
  contact: lugre
  theta: 1.0
