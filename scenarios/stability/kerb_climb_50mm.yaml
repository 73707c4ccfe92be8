# Dynamic stability test after ISO 7176-2 (docs/stability.md): kerb: climbing a 50 mm step square on at half and at full speed (casters, then drive wheels).
# Run the set with `wheeltwin stability --out DIR` (SIL, chair/config/chair.yaml's controller and
# limits); scored on the wheel-lift scale from the contact solve, logged at 1 kHz.
name: kerb-climb-50mm
description: >
  kerb: climbing a 50 mm step square on at half and at full speed (casters, then drive wheels).
duration_s: 5
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 1.0, w_radps: 0.0}
controller: {type: kanayama, state_source: estimated}
deploy: {mode: sil}
log: {rate_hz: 1000}
road:
  contact: lugre
  theta: 1.0
  obstacles:
    - {x_m: 3.0, y_m: 0.0, size_x_m: 4.0, size_y_m: 2.0, height_m: 0.05}
expect: {collision: true}   # the casters strike the kerb's face: expected
sweep:
  reference.v_mps: [0.5, 1.0]   # approach speed: half and full
