# ISO 7176-14 / obstacle detection: an obstacle appears in the path (a person stepping in,
# a door closing). A 0.8 m high box appears 1.5 m ahead of the chair's front at 2.5 s, while
# the chair drives straight at 0.8 m/s through the chair runtime (SIL); the supervisor must
# stop the chair on its ultrasound ranges (obstacle_stop_m 0.5 m) before contact.
name: obstacle_appearing
description: >
  Straight at 0.8 m/s on the LuGre road; road.obstacles[0] is absent until appear_s, then
  stands across the path.
reported: >
  The supervisor's obstacle stop: any range below 0.5 m overrides the command and brakes at
  the emergency deceleration (2 m/s^2, 0.16 m from 0.8 m/s): the chair stops about 0.3 m
  short of the box, never touching it.
duration_s: 6
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 0.8, w_radps: 0.0}
controller: {type: kanayama, state_source: estimated}
road:
  contact: lugre
  theta: 1.0
  obstacles:
    - {x_m: 3.8, y_m: 0.0, size_x_m: 0.2, size_y_m: 1.2, height_m: 0.8, appear_s: 2.5}
deploy: {mode: sil}
