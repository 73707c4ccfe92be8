name: showcase-go-stop-turn-go
description: "A sequence of pieces, continuous in pose: go 2 m, stop 1 s, turn 90 deg on the spot, go 1.5 m."
duration_s: 14
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: sequence
  steps:
    - {straight: {distance_m: 2.0}}
    - {hold: {duration_s: 1.0}}
    - {turn: {angle_deg: 90}}
    - {straight: {distance_m: 1.5}}
  limits: {v_max_mps: 0.8}
controller: {type: kanayama, state_source: estimated}
road: {contact: lugre, theta: 1.0}
