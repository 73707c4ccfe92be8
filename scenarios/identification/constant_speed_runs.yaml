name: ident-constant-speed-runs
description: >
  Identification manoeuvre for the friction: constant-speed runs forward at 0.1, 0.2, 0.4,
  0.6 and 0.8 m/s, then backward at the same speeds, each held 4 s after its ramp. At constant
  speed the drive torque balances rolling resistance and drivetrain friction (asymmetric
  Coulomb, viscous, Stribeck), which the recursive-least-squares first step fits.
duration_s: 52
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: sequence
  limits: {v_max_mps: 1.0, a_long_max_mps2: 0.5}
  steps:
    - speed: {v_mps: 0.1, duration_s: 4}
    - speed: {v_mps: 0.2, duration_s: 4}
    - speed: {v_mps: 0.4, duration_s: 4}
    - speed: {v_mps: 0.6, duration_s: 4}
    - speed: {v_mps: 0.8, duration_s: 4}
    - speed: {v_mps: 0.0, duration_s: 1}
    - speed: {v_mps: -0.1, duration_s: 4}
    - speed: {v_mps: -0.2, duration_s: 4}
    - speed: {v_mps: -0.4, duration_s: 4}
    - speed: {v_mps: -0.6, duration_s: 4}
    - speed: {v_mps: -0.8, duration_s: 4}
    - speed: {v_mps: 0.0, duration_s: 1}
controller:
  type: kanayama
  rate_hz: 200
  state_source: estimated
road: {contact: lugre, theta: 1.0}
