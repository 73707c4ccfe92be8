name: ident-chirp-forward
description: >
  Identification manoeuvre: a forward-speed chirp of +-0.12 m/s about 0.4 m/s, 0.1 to 1 Hz
  over 30 s (peak acceleration 0.73 m/s^2, within the runtime's 1 m/s^2). Excites mass and
  the drivetrain's dynamics over a band of frequencies.
duration_s: 38
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: sequence
  limits: {v_max_mps: 1.0, a_long_max_mps2: 0.8}
  steps:
    - speed: {v_mps: 0.4, duration_s: 2}
    - chirp: {amplitude_mps: 0.12, f0_hz: 0.1, f1_hz: 1.0, duration_s: 30}
    - speed: {v_mps: 0.0, duration_s: 4}
controller:
  type: kanayama
  rate_hz: 200
  state_source: estimated
road: {contact: lugre, theta: 1.0}
