name: showcase-corridor-doorway
description: >
  Drive along a 2 m wide corridor (y in [0, 2]) and turn left through a 0.8 m doorway in the
  wall y = 2 (x in [4.6, 5.4]); the chair is about 0.6 m wide, so the path runs straight and
  centred on x = 5 from y = 1.2 to 2.8 (0.1 m clearance each side). Comfort limits as below.
duration_s: 16
initial_pose: {x_m: 0.0, y_m: 0.6, heading_deg: 0}
reference:
  type: path
  waypoints:
    - {x_m: 0.0, y_m: 0.6, heading_deg: 0}
    - {x_m: 3.4, y_m: 0.6, heading_deg: 0}
    - {x_m: 5.0, y_m: 1.2, heading_deg: 90, leg_in_m: 0.3, curvature_1pm: 0}
    - {x_m: 5.0, y_m: 2.8, heading_deg: 90, curvature_1pm: 0}
    - {x_m: 6.5, y_m: 4.0, heading_deg: 0}
  limits: {v_max_mps: 1.0, a_long_max_mps2: 1.0, jerk_max_mps3: 2.0, a_lat_max_mps2: 0.8}
controller: {type: kanayama, state_source: estimated}
road: {contact: lugre, theta: 1.0}
