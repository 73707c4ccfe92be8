# Issue 16's downhill turn, as a new user tried it: a 136 kg occupant on a 6 deg slope with
# theta = 2, the kinematic law (kanayama + wheel-speed servos) turning at 1.2 m/s on a 2 m
# radius, on the chair's own sensors. Without the traction stage the servo brakes the unloaded
# inner wheel on the downhill half harder than its tyre can carry; it breaks away and spins
# backwards and the chair falls behind and off its path. With the stage (the default) the
# inner wheel's torque is held to its tyre and the governor slows the reference along the
# circle:
#   wheeltwin run scenarios/traction/downhill_turn_136kg_slope6_theta2.yaml --out runs/dt
#   wheeltwin run scenarios/traction/downhill_turn_136kg_slope6_theta2.yaml --traction off --out runs/dt_off
# summary.json "traction": path (cross-track) error, slip time above 0.3 m/s, reference delay.
name: downhill_turn_136kg_slope6_theta2
description: >
  Circle of radius 2 m at 1.2 m/s (w_r = 0.6 rad/s) across a 6 deg LuGre slope on theta = 2,
  136 kg occupant, kanayama with its wheel-speed servos on estimated states (chain sensors),
  two laps.
reported: "issue 16: inner wheel slip -1.3 m/s, 2.8 m behind and 2.2 m off the path without the stage"
duration_s: 25
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 1.2, w_radps: 0.6}
controller: {type: kanayama, state_source: estimated, assumed_theta: 2.0}
road: {contact: lugre, theta: 2.0, slope: {angle_deg: 6, uphill_heading_deg: 90}}
plant: {occupant_kg: 136}
