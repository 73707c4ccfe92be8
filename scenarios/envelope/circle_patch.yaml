# Envelope Monte Carlo (issue 16, docs/batch-and-tuning.md): Circles of radius 1 and 2.5 m from rest at 0.3-1.5 m/s on a road of theta 1-2 whose half x > 0 is a patch of theta 1-6 (the chair crosses its border twice a lap), slopes 0-8 deg, occupants 50-136 kg.
# Run with `wheeltwin batch scenarios/envelope --out DIR -j N`, classify with
# `wheeltwin envelope DIR --out DIR/report`. Estimated states, the chair's sensors (default).
name: envelope-circle-patch
description: >
  Circles of radius 1 and 2.5 m from rest at 0.3-1.5 m/s on a road of theta 1-2 whose half x > 0 is a patch of theta 1-6 (the chair crosses its border twice a lap), slopes 0-8 deg, occupants 50-136 kg.
duration_s: 10
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: circle, center_x_m: 0.0, center_y_m: 1.0, radius_m: 1.0, v_mps: 1.0, phase_deg: -90, ccw: true}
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
  transition_m: 0.05
  patches:
    - {name: slippery half, theta: 3.0, rect: {x_min_m: 0.0, x_max_m: 20.0, y_min_m: -20.0, y_max_m: 20.0}}
  slope: {angle_deg: 0, uphill_heading_deg: 0}
log: {rate_hz: 100}
sweep:
  zip:
    - {controller.type: [kanayama, backstepping_slip, sliding_mode, sliding_mode_robust], controller.gains: [../tuning/gains/kanayama.yaml, ../tuning/gains/backstepping_slip.yaml, ../tuning/gains/sliding_mode.yaml, ../tuning/gains/sliding_mode_robust.yaml]}
    - {reference.radius_m: [1.0, 2.5], reference.center_y_m: [1.0, 2.5]}
monte_carlo:
  seed: 16
  count: 13
  vary:
    reference.v_mps: {uniform: [0.3, 1.5]}
    road.theta: {uniform: [1, 2]}
    road.patches[0].theta: {uniform: [1, 6]}
    road.slope.angle_deg: {uniform: [0, 8]}
    road.slope.uphill_heading_deg: {choice: [0, 180, 90]}   # up, down, across the start heading
    plant.occupant_kg: {uniform: [50, 136]}
