# T4.1 with the plant's mass and inertia off by -30/+30 % from what the controller assumes:
# plain backstepping against the robust variant (the dissertation, ch. 4.3), in the twin (MuJoCo, high
# friction: no slip). Run with `wheeltwin batch` (6 runs); compare max errors from 6 s.
name: T4.1-robust-mismatch
description: >
  Dissertation case T4.1 (circle of radius 3 m from (1 m, 1 m, 0)) on a plant whose body
  masses and inertias are scaled by 0.7, 1.0 or 1.3 while the controller keeps the nominal
  model: backstepping (4.2) against robust backstepping (4.3).
reported: "robust term keeps tracking under mass and inertia mismatch"
duration_s: 20
initial_pose: {x_m: 1.0, y_m: 1.0, heading_deg: 0}
reference:
  type: lissajous
  A_m: 3.0
  a_radps: 0.39269908169872414   # pi/8
  p_rad: 1.5707963267948966      # pi/2
  B_m: 3.0
  b_radps: 0.39269908169872414
  q_rad: 0.0
controller:
  type: backstepping
  state_source: oracle
  rate_hz: 200
  torque_limit_Nm: 60
road:
  friction: 2.0
expect:
  from_s: 6
  position_error_below_m: 0.05
  heading_error_below_deg: 3
sweep:
  controller.type: [backstepping, backstepping_robust]
  plant.mass_scale: [0.7, 1.0, 1.3]
