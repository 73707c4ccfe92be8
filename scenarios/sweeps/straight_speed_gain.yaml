# A small sweep for the batch tests, the benchmark and the Slurm example: a straight line
# (E9.1-like, shortened) over two reference speeds and three heading gains, 6 runs.
name: straight_sweep
description: E9.1-like straight line, 3 s, reference speed x Kanayama k_x.
duration_s: 3
initial_pose: {x_m: 0.0, y_m: 0.05, heading_deg: 2}
reference: {type: constant, v_mps: 0.2, w_radps: 0.0, start: {x_m: 0, y_m: 0, heading_deg: 0}}
controller:
  type: kanayama
  state_source: oracle
road:
  friction: 0.8
sweep:
  reference.v_mps: [0.2, 0.4]
  controller.gains.k_x: {from: 1.0, to: 3.0, step: 1.0}
