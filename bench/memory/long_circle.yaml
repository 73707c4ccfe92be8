# bench_run_memory's default scenario: the dissertation's T4.1 circle (backstepping on
# oracle states, no slip) at a 5 ms implicit physics step, so that an hour of simulated time
# runs in minutes; the log keeps its 100 Hz default, and the log is what grows with the run.
name: memory-long-circle
duration_s: 60
initial_pose: {x_m: 1.0, y_m: 1.0, heading_deg: 0}
reference:
  type: lissajous
  A_m: 3.0
  a_radps: 0.39269908169872414   # pi/8
  p_rad: 1.5707963267948966      # pi/2
  B_m: 3.0
  b_radps: 0.39269908169872414
  q_rad: 0.0
physics: {timestep_s: 0.005, integrator: implicit}
controller:
  type: backstepping
  state_source: oracle
  rate_hz: 200
  torque_limit_Nm: 60
road:
  friction: 2.0
log: {rate_hz: 100}
