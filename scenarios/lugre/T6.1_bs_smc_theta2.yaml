name: T6.1-lugre
description: >
  Dissertation case T6.1 (backstepping + sliding mode) on the LuGre tyre: as T5.1, theta = 2.
  The dissertation's backstepping + sliding mode (ch. 6.1, boundary layer) on oracle
  states, LuGre gains matched to the twin's tyre. Like T5.1's slip backstepping it converges on
  the reduced slip plant (even with a 60 N m limit) but not on this chair: the turn shifts the
  load off the inner wheel, the wheels spin up in opposite directions, the chair yaws at up to
  11 rad/s and rolls over at 2.1 s (status tipped).
reported: "converges, chattering visible"
duration_s: 12
initial_pose: {x_m: 3.0, y_m: 0.0, heading_deg: 180}
reference:
  type: constant
  v_mps: 1.5
  w_radps: 1.0
  start: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
controller:
  type: sliding_mode
  state_source: oracle
  gains: {sigma0: 300, sigma1: 5, sigma2: 0.005, mu_c: 0.7, mu_s: 0.9, v_s: 0.1}
  rate_hz: 200
  torque_limit_Nm: 60
road:
  contact: lugre
  theta: 2.0
