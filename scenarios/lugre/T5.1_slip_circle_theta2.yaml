name: T5.1-lugre
description: >
  Dissertation case T5.1 on the LuGre tyre: tracking v_r = 1.5 m/s, w_r = 1 rad/s (a circle of
  radius 1.5 m) from the reference start (0, 0, 0), chair starting at (3 m, 0, 180 deg), road
  condition theta = 2. The dissertation's slip backstepping needs torques up to ~1000 N m; this
  chair's motors give 60 N m and it tips backwards at about 62 N m, so the dissertation's law
  tips it over here (see T5.1_backstepping_slip_theta2.yaml). This file runs the kinematic law
  with wheel-speed servos on oracle states, which converges within the chair's limits.
reported: "converges within ~8 s; torques up to ~1000"
duration_s: 12
initial_pose: {x_m: 3.0, y_m: 0.0, heading_deg: 180}
reference:
  type: constant
  v_mps: 1.5
  w_radps: 1.0
  start: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
controller:
  type: kanayama
  state_source: oracle
  gains: {k_x: 1.5, k_y: 1.0, k_th: 2.0}
  rate_hz: 200
  torque_limit_Nm: 60
road:
  contact: lugre
  theta: 2.0
expect:
  from_s: 8
  position_error_below_m: 0.05
