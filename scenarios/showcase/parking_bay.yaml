name: showcase-parking-bay
description: >
  Turn into a 1.2 m wide parking bay (x in [3.4, 4.6]) and stop straight and centred on
  x = 4 (forward parking; the planner has no reverse driving yet).
duration_s: 10
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: path
  waypoints:
    - {x_m: 0.0, y_m: 0.0, heading_deg: 0}
    - {x_m: 2.0, y_m: 0.0, heading_deg: 0}
    - {x_m: 4.0, y_m: 1.4, heading_deg: 90, leg_in_m: 0.4, curvature_1pm: 0}
    - {x_m: 4.0, y_m: 2.4, heading_deg: 90, curvature_1pm: 0}
  limits: {v_max_mps: 0.8, a_long_max_mps2: 1.0, jerk_max_mps3: 2.0, a_lat_max_mps2: 0.8}
controller: {type: kanayama, state_source: estimated}
road: {contact: lugre, theta: 1.0}
expect: {from_s: 9, position_error_below_m: 0.05}
