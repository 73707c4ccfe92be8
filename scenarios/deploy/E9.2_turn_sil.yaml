name: E9.2-sil
description: >
  Dissertation experiment E9.2 (0.2 m/s at 20 deg/s, a circle of radius 0.57 m) on the
  LuGre road, through the chair runtime's own loop code in the twin's process (SIL).
reported: "stopped before steady state (room too small)"
duration_s: 10
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 0.2, w_radps: 0.3490658503988659}
controller:
  type: kanayama
  state_source: estimated
road: {contact: lugre, theta: 1.0}
deploy: {mode: sil}
expect:
  from_s: 4
  speed_error_below_mps: 0.04
