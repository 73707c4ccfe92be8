# Dynamic stability test after ISO 7176-2 (docs/stability.md): kerb: up a 3 deg ramp onto two 50 mm platforms side by side at full speed; the right one ends 1.5 m on, so the right drive wheel and caster drop 50 mm while the left stay up.
# Run the set with `wheeltwin stability --out DIR` (SIL, chair/config/chair.yaml's controller and
# limits); scored on the wheel-lift scale from the contact solve, logged at 1 kHz.
name: kerb-drop-one-side-50mm
description: >
  kerb: up a 3 deg ramp onto two 50 mm platforms side by side at full speed; the right one ends 1.5 m on, so the right drive wheel and caster drop 50 mm while the left stay up.
duration_s: 6
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 1.0, w_radps: 0.0}
controller: {type: kanayama, state_source: estimated}
deploy: {mode: sil}
log: {rate_hz: 1000}
road:
  contact: lugre
  theta: 1.0
  ramps:
    - {x_m: 1.0, y_m: 0.25, heading_deg: 0, angle_deg: 3, length_m: 0.955, width_m: 0.36, top_length_m: 4.0}
    - {x_m: 1.0, y_m: -0.25, heading_deg: 0, angle_deg: 3, length_m: 0.955, width_m: 0.36, top_length_m: 1.5}
