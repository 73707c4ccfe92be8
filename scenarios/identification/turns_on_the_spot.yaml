name: ident-turns-on-the-spot
description: >
  Identification manoeuvre: turns on the spot at 0.3, 0.6 and 0.9 rad/s, then the other way,
  each ramped at 1 rad/s^2 and held 4 s. Excites the yaw inertia (the ramps) and the tyre's
  lateral and spin friction (the steady turns).
duration_s: 34
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: sequence
  turn_limits: {w_max_radps: 0.9, w_dot_max_radps2: 1.0, w_ddot_max_radps3: 3.0}
  steps:
    - speed: {w_radps: 0.3, duration_s: 4}
    - speed: {w_radps: 0.6, duration_s: 4}
    - speed: {w_radps: 0.9, duration_s: 4}
    - speed: {w_radps: 0.0, duration_s: 1}
    - speed: {w_radps: -0.3, duration_s: 4}
    - speed: {w_radps: -0.6, duration_s: 4}
    - speed: {w_radps: -0.9, duration_s: 4}
    - speed: {w_radps: 0.0, duration_s: 1}
controller:
  type: kanayama
  rate_hz: 200
  state_source: estimated
road: {contact: lugre, theta: 1.0}
