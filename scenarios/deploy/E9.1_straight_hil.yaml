name: E9.1-hil
description: >
  Dissertation experiment E9.1 (0.2 m/s straight, estimates at 200 Hz) on the LuGre road,
  in HIL: the twin plays the chair's sub-controller and host over the authenticated link on
  loopback to a separate wheeltwin-controller process (the runtime as on the chair, link
  backend); runs in real time.
reported: "reaches 0.2 m/s within 4 s, then max speed error 0.04 m/s"
duration_s: 12
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 0.2, w_radps: 0.0}
controller:
  type: kanayama
  state_source: estimated
road: {contact: lugre, theta: 1.0}
deploy: {mode: hil, config: ../../chair/config/chair.yaml}
expect:
  from_s: 4
  speed_error_below_mps: 0.04
