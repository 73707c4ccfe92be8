# Envelope Monte Carlo (issue 16, docs/batch-and-tuning.md): Go 1.5 m, stop, go 1.5 m, stop at 0.3-1.5 m/s and 0.5-2 m/s^2 on a uniform road (theta 1-6), slopes 0-8 deg up, down or across, occupants 50-136 kg.
# Run with `wheeltwin batch scenarios/envelope --out DIR -j N`, classify with
# `wheeltwin envelope DIR --out DIR/report`. Estimated states, the chair's sensors (default).
name: envelope-stop-start-uniform
description: >
  Go 1.5 m, stop, go 1.5 m, stop at 0.3-1.5 m/s and 0.5-2 m/s^2 on a uniform road (theta 1-6), slopes 0-8 deg up, down or across, occupants 50-136 kg.
duration_s: 10
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: sequence
  steps:
    - {straight: {distance_m: 1.5}}
    - {hold: {duration_s: 0.8}}
    - {straight: {distance_m: 1.5}}
    - {hold: {duration_s: 0.8}}
  limits: {v_max_mps: 1.0, a_long_max_mps2: 1.0, jerk_max_mps3: 4.0}
controller:
  type: kanayama
  gains: ../tuning/gains/kanayama.yaml
  state_source: estimated
  estimator: ekf
  rate_hz: 200
  torque_limit_Nm: 60
road:
  contact: lugre
  theta: 1.0
  slope: {angle_deg: 0, uphill_heading_deg: 0}
log: {rate_hz: 100}
sweep:
  zip:
    - {controller.type: [kanayama, backstepping_slip, sliding_mode, sliding_mode_robust], controller.gains: [../tuning/gains/kanayama.yaml, ../tuning/gains/backstepping_slip.yaml, ../tuning/gains/sliding_mode.yaml, ../tuning/gains/sliding_mode_robust.yaml]}
monte_carlo:
  seed: 16
  count: 26
  vary:
    reference.limits.v_max_mps: {uniform: [0.3, 1.5]}
    reference.limits.a_long_max_mps2: {uniform: [0.5, 2.0]}
    road.theta: {uniform: [1, 6]}
    road.slope.angle_deg: {uniform: [0, 8]}
    road.slope.uphill_heading_deg: {choice: [0, 180, 90]}   # up, down, across the start heading
    plant.occupant_kg: {uniform: [50, 136]}
