name: showcase-dry-to-ice
description: >
  Straight run at 1 m/s from dry floor (theta = 1) onto an icy patch (theta = 5) from x = 3 m
  to x = 6 m with a 0.3 m transition, LuGre tyre.
duration_s: 9
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: constant
  v_mps: 1.0
controller:
  type: kanayama
  rate_hz: 200
  torque_limit_Nm: 60
road:
  contact: lugre
  theta: 1.0
  transition_m: 0.3
  patches:
    - name: ice
      theta: 5.0
      rect: {x_min_m: 3.0, x_max_m: 6.0, y_min_m: -2.0, y_max_m: 2.0}
