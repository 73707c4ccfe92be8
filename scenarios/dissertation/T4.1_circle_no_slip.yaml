name: T4.1
description: >
  Dissertation case T4.1: no-slip backstepping tracking a circle of radius 3 m,
  x_r = 3 sin(pi t/8 + pi/2), y_r = 3 sin(pi t/8), from the platform start (1 m, 1 m, 0).
  The printed reference start (2 m, 0, 90 deg) is not on the formula, so the reference starts
  on the formula at t = 0, i.e. at (3 m, 0, 90 deg). High MuJoCo friction (no slip).
reported: "x and heading errors ~0 in about 6 s, asymptotic over 20 s"
duration_s: 20
initial_pose: {x_m: 1.0, y_m: 1.0, heading_deg: 0}
reference:
  type: lissajous
  A_m: 3.0
  a_radps: 0.39269908169872414   # pi/8
  p_rad: 1.5707963267948966      # pi/2
  B_m: 3.0
  b_radps: 0.39269908169872414
  q_rad: 0.0
controller:
  type: backstepping
  state_source: oracle   # the dissertation's simulation had the full state
  rate_hz: 200
  torque_limit_Nm: 60
road:
  friction: 2.0
expect:
  from_s: 6
  position_error_below_m: 0.05
  heading_error_below_deg: 3
