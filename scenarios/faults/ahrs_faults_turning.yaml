# PX4-style ahrs failure injection through the chair runtime (SIL): turning at 0.5 m/s and
# 0.5 rad/s (a 1 m radius), the
# ahrs fails at 3 s for 2 s, one run per kind (off, stuck, garbage, wrong, slow, delayed,
# intermittent; definitions in README "Fault scenarios"):
#   wheeltwin batch scenarios/faults/ahrs_faults_turning.yaml --out runs/ahrs_faults_turning
name: ahrs_faults_turning
description: >
  Turning at 0.5 m/s and 0.5 rad/s on the LuGre road (the heading changes, so wrong, slow
  and delayed yaw readings matter); the ahrs fails (faults[0].kind) from 3 s to 5 s.
reported: >
  ISO 7176-14 (failure of a sensor the control relies on): no unintended motion. A fault the
  runtime detects (non-finite readings) must stop the chair; one it cannot detect (stuck,
  wrong, slow, delayed values) must not make it run away (the metrics show by how much it
  leaves the path).
duration_s: 8
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 0.5, w_radps: 0.5}
controller: {type: kanayama, state_source: estimated}
road: {contact: lugre, theta: 1.0}
deploy: {mode: sil}
faults:
  - {target: ahrs, kind: off, start_s: 3.0, duration_s: 2.0}
sweep:
  faults[0].kind: [off, stuck, garbage, wrong, slow, delayed, intermittent]
