# Braking on ice (issue 15's theta acceptance, docs/estimator.md): the chair runs 2.5 m at
# 1 m/s on an icy floor (theta 5: a fifth of the dry friction) and brakes at 2.5 m/s^2, more
# than the ice gives, with the traction stage off: the tyres slide at the start and in the
# stop (the chair slides back a little and the law brings it home). The EKF runs alongside the
# kinematic law (oracle states) and must find theta = 5 from its prior of 1 within 1 s of the
# demand passing half the available friction
# (test EkfTheta.BrakingOnIceFindsThePatchThetaWithinOneSecondOnIdealSensors).
name: braking-on-ice
description: >
  Straight 2.5 m at 1 m/s on ice (theta 5), then a stop at 2.5 m/s^2 and a 2 s hold; LuGre
  tyre, kanayama on oracle states with the EKF alongside (prior theta 1).
duration_s: 8
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: sequence
  steps:
    - {straight: {distance_m: 2.5}}
    - {hold: {duration_s: 2.0}}
  limits: {v_max_mps: 1.0, a_long_max_mps2: 2.5, jerk_max_mps3: 10.0}
controller:
  type: kanayama
  state_source: oracle
  estimator: ekf
  rate_hz: 200
  torque_limit_Nm: 60
  traction: {enabled: false}
road:
  contact: lugre
  theta: 5.0
expect: {from_s: 7, position_error_below_m: 0.05, speed_error_below_mps: 0.01}
