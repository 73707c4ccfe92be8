name: showcase-figure-eight
description: A figure eight of two 1.2 m lobes through waypoints with headings (Bezier, G1).
duration_s: 24
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 45}
reference:
  type: path
  waypoints:
    - {x_m: 0.0, y_m: 0.0, heading_deg: 45}
    - {x_m: 2.0, y_m: 1.2, heading_deg: 0}
    - {x_m: 3.2, y_m: 0.0, heading_deg: -90}
    - {x_m: 2.0, y_m: -1.2, heading_deg: 180}
    - {x_m: 0.0, y_m: 0.0, heading_deg: 135}
    - {x_m: -2.0, y_m: 1.2, heading_deg: 180}
    - {x_m: -3.2, y_m: 0.0, heading_deg: 270}
    - {x_m: -2.0, y_m: -1.2, heading_deg: 360}
    - {x_m: 0.0, y_m: 0.0, heading_deg: 405}
  limits: {v_max_mps: 1.0, a_long_max_mps2: 1.0, jerk_max_mps3: 2.0, a_lat_max_mps2: 0.8}
controller: {type: kanayama, state_source: estimated}
road: {contact: lugre, theta: 1.0}
