# The tuning set of slip_backstepping_t51.yaml: dissertation case T5.1 (slip backstepping
# on a circle of radius 1.5 m at v_r = 1.5 m/s, w_r = 1 rad/s, from (0, 0, 0) towards a
# reference starting at (3 m, 0, 180 deg)) on LuGre contact, at road condition theta in
# {1, 2, 3} with the occupant mass at -20 % and +20 % of the model's 75 kg: 6 runs.
# Gains: the law's defaults (dissertation style, see the tuning report).
name: T5.1_tune
description: T5.1-like slip backstepping circle on LuGre contact, theta x occupant mass.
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
  theta: 2
sweep:
  road.theta: [1, 2, 3]
  plant.occupant_kg: [60, 90]
