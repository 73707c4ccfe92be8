# The fixed sweep of bench_batch: the E9.1-like straight line of
# scenarios/sweeps/straight_speed_gain.yaml (3 s) over four reference speeds and six heading
# gains, 24 runs, so that each of two workers has a dozen runs and the tail of the last run
# weighs little in the scaling ratio.
name: batch_throughput
description: E9.1-like straight line, 3 s, reference speed x Kanayama k_x (24 runs).
duration_s: 3
initial_pose: {x_m: 0.0, y_m: 0.05, heading_deg: 2}
reference: {type: constant, v_mps: 0.2, w_radps: 0.0, start: {x_m: 0, y_m: 0, heading_deg: 0}}
controller:
  type: kanayama
  state_source: oracle
road:
  friction: 0.8
sweep:
  reference.v_mps: [0.2, 0.3, 0.4, 0.5]
  controller.gains.k_x: {from: 0.5, to: 3.0, step: 0.5}
