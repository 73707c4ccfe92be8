# ISO 7176-14 (motor thermal protection): a stalled drive with blocked motor fans must shut
# down before the motors overheat, and stay down until the local reset. The chair drives at
# 0.3 m/s into a 0.12 m kerb that its casters cannot climb and its ultrasound beams (0.18 m
# above the floor) pass over; the controller pushes at its torque limit, the motors heat
# through the twin's thermal model (runtime::MotorThermal) with the fan blocked (gain x 10).
name: over_temperature_stall
description: >
  Driving into a kerb the casters cannot climb: stall current with blocked motor fans until
  the 65 deg C over-temperature latch trips.
reported: >
  ISO 7176-14: thermal protection. The supervisor latches a shutdown (drive power off) when a
  motor reaches 65 deg C and keeps it latched (no network reset; the local reset is never
  pressed here).
duration_s: 100
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference: {type: constant, v_mps: 0.3, w_radps: 0.0}
# the stall needs the law's full torque against the kerb: the traction stage would cut it
# (the wheels slip at the kerb) and the motors would stay below the latch (54 deg C at 100 s).
# Reviewed (docs/traction.md): the stage is right to cut a wheel spinning against a kerb (a
# blocked wheel that does not slip keeps its torque up to its friction cap, 87 N m here, above
# the 60 N m limit), so with it a chair never reaches stall current this way. This scenario is
# the test rig of ISO 7176-14's locked-rotor condition, for the supervisor's thermal latch:
# hence the stage off here only.
controller: {type: kanayama, state_source: estimated, traction: {enabled: false}}
road:
  contact: lugre
  theta: 1.0
  obstacles:
    - {x_m: 1.3, y_m: 0.0, size_x_m: 0.3, size_y_m: 2.0, height_m: 0.12}
deploy: {mode: sil}
log: {rate_hz: 20}
faults:
  - {target: motor, kind: fan_blocked, gain_scale: 10}
# the chair stalls against the kerb (its footplates touch it): an expected collision
expect: {collision: true}
