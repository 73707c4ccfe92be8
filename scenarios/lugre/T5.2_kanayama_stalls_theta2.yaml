name: T5.2-kanayama-stalls
description: >
  Dissertation case T5.2 on the LuGre tyre: point stabilisation (v_r = w_r = 0) at the
  reference pose (2 m, 0, 0) from (0, 1 m, -5 deg), theta = 2. Brockett's condition: no smooth
  time-invariant feedback stabilises a pose, so the tracking laws stall with a lateral offset
  (see T5.2_kanayama_stalls_theta2.yaml). This file runs the switching end-game (the gyroscopic-platform paper): a
  polar-coordinate point-stabilisation law, then a PID inside an elliptic commutation region.
  This variant runs the plain kinematic tracking law to show the stall.
reported: "x, y errors -> 0; heading error oscillates (bounded)"
duration_s: 15
initial_pose: {x_m: 0.0, y_m: 1.0, heading_deg: -5}
reference:
  type: hold
  pose: {x_m: 2.0, y_m: 0.0, heading_deg: 0}
controller:
  type: kanayama
  state_source: oracle
  rate_hz: 200
  torque_limit_Nm: 60
road:
  contact: lugre
  theta: 2.0
