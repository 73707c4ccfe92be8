name: E9.2
description: >
  Dissertation experiment E9.2 on the real chair: v = 0.2 m/s with w = 20 deg/s (a circle of
  radius 0.57 m) on the lab floor; the experiment was stopped before steady state because the
  room was too small. The twin runs it to steady state.
reported: "stopped before steady state (room too small)"
duration_s: 15
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 0.2, w_radps: 0.3490658503988659}
controller:
  type: kanayama
  state_source: estimated
road:
  friction: 0.8
expect:
  from_s: 4
  speed_error_below_mps: 0.04
