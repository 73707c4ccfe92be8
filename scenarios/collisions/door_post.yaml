# A run that ends against a door post: the chair drives straight through a doorway whose
# right post (a 0.1 m square, 1.0 m tall box) stands 0.06 m inside the right drive wheel's
# track. With the library alone there is no obstacle stop, so the chair drives into the
# post; before collisions were detected such a run ended `ok` with an empty cause (a drive
# wheel's load jumped to 2.5 kN while the other's fell to 0).
name: collision-door-post
description: >
  Straight at 0.5 m/s into a doorway whose right post stands in the right wheel's track.
reported: >
  The collision is the expected outcome (expect.collision): summary.json lists it as an
  event with the chair's geom, the post and the peak contact force. Without
  `expect: {collision: true}` the run's status is `collided` (exit 1).
duration_s: 5
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 0.5, w_radps: 0.0}
controller: {type: kanayama, state_source: estimated}
road:
  contact: lugre
  theta: 1.0
  obstacles:
    - {x_m: 2.0, y_m: -0.26, size_x_m: 0.1, size_y_m: 0.1, height_m: 1.0}
    - {x_m: 2.0, y_m: 0.66, size_x_m: 0.1, size_y_m: 0.1, height_m: 1.0}
expect: {collision: true}
