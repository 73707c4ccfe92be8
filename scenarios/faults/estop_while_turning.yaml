# ISO 7176-14: the emergency stop brings the chair to rest, whatever it is doing. The chair
# drives an arc (0.6 m/s, 0.6 rad/s) through the chair runtime (SIL); the e-stop input reads
# pressed from 3 s on.
name: estop_while_turning
description: >
  An arc of radius 1 m at 0.6 m/s on the LuGre road; the e-stop is pressed at 3 s and held.
reported: >
  ISO 7176-14 (emergency stop): PWM at stop and drive power off within one control period
  (5 ms) of the press; the chair comes to rest and stays there while the e-stop is held.
duration_s: 6
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 0.6, w_radps: 0.6}
controller: {type: kanayama, state_source: estimated}
road: {contact: lugre, theta: 1.0}
deploy: {mode: sil}
faults:
  - {target: estop, kind: pressed, start_s: 3.0}
