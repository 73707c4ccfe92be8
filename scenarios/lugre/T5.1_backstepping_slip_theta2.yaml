name: T5.1-backstepping-slip
description: >
  Dissertation case T5.1 on the LuGre tyre: tracking v_r = 1.5 m/s, w_r = 1 rad/s (a circle of
  radius 1.5 m) from the reference start (0, 0, 0), chair starting at (3 m, 0, 180 deg), road
  condition theta = 2, with the dissertation's controller: backstepping with slip (ch. 5)
  on oracle states, its LuGre gains matched to the twin's tyre. On the reduced slip plant it
  converges, within 60 N m even; on this chair (casters, load transfer, sideways patch slip)
  the first turn unloads the inner wheel, the wheels spin up in opposite directions (slip
  speeds up to 6 m/s), the chair yaws at up to 11 rad/s and rolls over at 2.1 s: status tipped.
reported: "converges within ~8 s; torques up to ~1000"
duration_s: 12
initial_pose: {x_m: 3.0, y_m: 0.0, heading_deg: 180}
reference:
  type: constant
  v_mps: 1.5
  w_radps: 1.0
  start: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
controller:
  type: backstepping_slip
  state_source: oracle
  gains: {sigma0: 300, sigma1: 5, sigma2: 0.005, mu_c: 0.7, mu_s: 0.9, v_s: 0.1}
  rate_hz: 200
  torque_limit_Nm: 60
road:
  contact: lugre
  theta: 2.0
