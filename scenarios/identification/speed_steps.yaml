name: ident-speed-steps
description: >
  Identification manoeuvre: forward speed steps 0.2, 0.5, 0.8, 0.4 m/s and a stop, each
  ramped at the runtime's acceleration limit (1 m/s^2) and held 4 s. Excites the mass (the
  ramps), the motor constant and the tyre's longitudinal slip (the acceleration at each step).
duration_s: 26
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: sequence
  limits: {v_max_mps: 1.0, a_long_max_mps2: 1.0}
  steps:
    - speed: {v_mps: 0.2, duration_s: 4}
    - speed: {v_mps: 0.5, duration_s: 4}
    - speed: {v_mps: 0.8, duration_s: 4}
    - speed: {v_mps: 0.4, duration_s: 4}
    - speed: {v_mps: 0.0, duration_s: 4}
controller:
  type: kanayama
  rate_hz: 200
  state_source: estimated
road: {contact: lugre, theta: 1.0}
