# The held-out set of slip_backstepping_t51.yaml: never tuned on. Other road conditions
# (theta 1.5 and 4) on the T5.1 circle, and another path (a slower, wider circle).
name: T5.1_held_out
description: T5.1-like slip backstepping, other thetas and another circle.
duration_s: 8
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: constant
  v_mps: 1.5
  w_radps: 1.0
  start: {x_m: 3.0, y_m: 0.0, heading_deg: 180}
controller:
  type: backstepping_slip
  rate_hz: 200
  torque_limit_Nm: 60        # the chair's motors (models/README.md)
  # the law's tyre model matched to the twin's default tyre (wheelchair_pneumatic_indoor)
  gains: {sigma0: 300, sigma1: 5, sigma2: 0.005, mu_c: 0.7, mu_s: 0.9, v_s: 0.1}
  state_source: oracle
road:
  contact: lugre
  theta: .NaN
sweep:
  zip:
    - {road.theta: [1.5, 4, 2], reference.v_mps: [1.5, 1.5, 1.0], reference.w_radps: [1.0, 1.0, 0.4]}
