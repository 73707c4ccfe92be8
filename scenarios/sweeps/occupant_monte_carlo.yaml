# Robustness of the straight line to the occupant and the floor: 8 Monte Carlo samples of
# occupant mass (uniform) and floor friction (normal, clamped) at each of two speeds.
name: occupant_mc
description: E9.1-like straight line, 3 s, occupant mass and friction drawn per sample.
duration_s: 3
initial_pose: {x_m: 0.0, y_m: 0.05, heading_deg: 0}
reference: {type: constant, v_mps: 0.3, w_radps: 0.0, start: {x_m: 0, y_m: 0, heading_deg: 0}}
controller:
  type: kanayama
  state_source: oracle
road:
  friction: 0.8
sweep:
  zip:
    - {reference.v_mps: [0.2, 0.4], reference.w_radps: [0.0, 0.1]}
monte_carlo:
  seed: 7
  count: 8
  vary:
    plant.occupant_kg: {uniform: [60, 120]}
    road.friction: {normal: [0.8, 0.1], clamp: [0.5, 1.1]}
