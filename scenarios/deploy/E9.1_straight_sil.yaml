name: E9.1-sil
description: >
  Dissertation experiment E9.1 (0.2 m/s straight, estimates at 200 Hz) on the LuGre road,
  through the chair runtime's own loop code in the twin's process (SIL): safety supervisor,
  setpoint limits, the library's ControlLoop, torque to PWM through the DC motor model.
reported: "reaches 0.2 m/s within 4 s, then max speed error 0.04 m/s"
duration_s: 12
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 0.2, w_radps: 0.0}
controller:
  type: kanayama
  state_source: estimated
road: {contact: lugre, theta: 1.0}
deploy: {mode: sil, config: ../../chair/config/chair.yaml}
expect:
  from_s: 4
  speed_error_below_mps: 0.04
