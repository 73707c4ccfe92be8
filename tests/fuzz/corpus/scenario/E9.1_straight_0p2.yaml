name: E9.1
description: >
  Dissertation experiment E9.1 on the real chair: a straight line at 0.2 m/s on the lab floor,
  the controller running on encoder + AHRS estimates at 200 Hz.
reported: "reaches 0.2 m/s within 4 s, then max speed error 0.04 m/s"
duration_s: 12
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 0.2, w_radps: 0.0}
controller:
  type: kanayama
  state_source: estimated
road:
  friction: 0.8
expect:
  from_s: 4
  speed_error_below_mps: 0.04
