# ISO 7176-14 (power and control systems): loss of the command signal must bring the chair
# to a stop. Top speed (the runtime's 1.0 m/s speed limit) on flat ground through the chair
# runtime (SIL); the host's commands stop arriving at a random time. The stopping distance
# (summary metric stopping_distance_m, measured from the command loss) over 1000 seeded runs:
#   wheeltwin batch scenarios/faults/command_loss_flat.yaml --out runs/loss_flat
name: command_loss_flat
description: >
  Straight at the 1.0 m/s speed limit on a flat LuGre road; the host's commands are lost from
  faults[0].start_s on. Varied: loss time, occupant mass, road condition.
reported: >
  ISO 7176-14: a lost command stops the chair and it stays stopped (no runaway). The runtime's
  watchdog declares a command older than 0.1 s stale and ramps to rest at the emergency
  deceleration 2 m/s^2 (0.5 s from 1 m/s): about 0.1 m + 0.25 m of travel after the loss.
duration_s: 6.5
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 1.0, w_radps: 0.0}
controller: {type: kanayama, state_source: estimated}
road: {contact: lugre, theta: 1.0}
plant: {occupant_kg: 90}
deploy: {mode: sil}
faults:
  - {target: command, kind: off, start_s: 4.0}
monte_carlo:
  seed: 7176
  count: 1000
  vary:
    faults[0].start_s: {uniform: [3.0, 5.0]}
    plant.occupant_kg: {uniform: [50, 136]}
    road.theta: {uniform: [1.0, 2.0]}
