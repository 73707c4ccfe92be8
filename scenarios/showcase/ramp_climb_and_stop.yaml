name: showcase-ramp-climb
description: >
  Climb a 6 deg, 2.5 m ramp at 0.5 m/s onto its flat top and hold the pose there, LuGre tyre.
duration_s: 14
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: hold
  pose: {x_m: 4.2, y_m: 0.0, heading_deg: 0}
controller:
  type: kanayama
  rate_hz: 200
  torque_limit_Nm: 60
road:
  contact: lugre
  ramps:
    - {x_m: 1.0, y_m: 0.0, heading_deg: 0, angle_deg: 6, length_m: 2.5, width_m: 1.6, top_length_m: 2.0}
