name: T4.2
description: >
  Dissertation case T4.2: no-slip backstepping on x_r = 3 sin(pi t/8 + pi/2),
  y_r = 3 sin(pi t/10), from the platform start (1 m, 1 m, 0). The printed reference start is
  (2 m, 0, 90 deg); the formula starts at (3 m, 0) heading 90 deg, which is used. The
  dissertation plots the torque limit at +-50 N m and notes better tracking with looser limits;
  this chair's motors are limited to 60 N m (see models/README.md).
reported: "tracks; better with looser torque limits (limit plotted at +-50)"
duration_s: 20
initial_pose: {x_m: 1.0, y_m: 1.0, heading_deg: 0}
reference:
  type: lissajous
  A_m: 3.0
  a_radps: 0.39269908169872414   # pi/8
  p_rad: 1.5707963267948966      # pi/2
  B_m: 3.0
  b_radps: 0.3141592653589793    # pi/10
  q_rad: 0.0
controller:
  type: backstepping
  state_source: oracle   # the dissertation's simulation had the full state
  torque_limit_Nm: 50
road:
  friction: 2.0
expect:
  from_s: 8
  position_error_below_m: 0.1
