name: ident-chirp-yaw
description: >
  Identification manoeuvre: a yaw-rate chirp on the spot, +-0.4 rad/s, 0.1 to 0.5 Hz over
  30 s (peak yaw acceleration 1.2 rad/s^2, within the runtime's 2 rad/s^2). Excites the yaw
  inertia, the tyre's spin (bore) moment and the caster swivel.
duration_s: 33
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: sequence
  turn_limits: {w_max_radps: 0.8, w_dot_max_radps2: 1.0, w_ddot_max_radps3: 3.0}
  steps:
    - hold: {duration_s: 1}
    - chirp: {amplitude_radps: 0.4, f0_hz: 0.1, f1_hz: 0.5, duration_s: 30}
    - hold: {duration_s: 2}
controller:
  type: kanayama
  rate_hz: 200
  state_source: estimated
road: {contact: lugre, theta: 1.0}
