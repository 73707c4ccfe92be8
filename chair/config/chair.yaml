# Example configuration of the chair's runtime, wheeltwin-controller.
# Every key is optional; the values shown are the defaults.
controller:
  type: kanayama            # a law of the controller library
  # estimator: chain        # chain (the dissertation's) or ekf (docs/estimator.md); absent:
                            # ekf for the slip laws, chain for the others
  gains:                    # the law's GainSpec names, or a gains file of this law (relative
    k_x: 1.5                # to this file): gains: best_gains.yaml; `wheeltwin tune` writes
                            # one (law: + gains:); --gains FILE layers one on top
    k_y: 2.0
    k_th: 3.0
    servo_kp: 60.0
    servo_ki: 300.0
    feedforward: 1.0

platform:                   # the dissertation's symbols (ch. 3): the chair of
  m_kg: 196.6               # models/wheelchair.xml with a 75 kg occupant (models/README.md;
  m_w_kg: 3.0               # tests/deploy checks these against the twin's derive_platform)
  I_kgm2: 9.13
  I_w_kgm2: 0.1609          # wheel 0.038 + motor armature 0.1229
  R_m: 0.27
  r_m: 0.1697               # loaded rolling radius (0.17 m tyre less the static deflection)
  d_m: 0.1661
  h_cg_m: 0.440             # whole chair's centre of mass above the floor (models/README.md)
  wheelbase_m: 0.47         # drive axle to caster contacts (models/README.md)

loop:
  rate_hz: 200.0
  torque_limit_Nm: 60.0
  torque_rate_limit_Nmps: 4000.0
  max_input_age_s: 0.05

traction:                   # traction and stability stage (docs/traction.md)
  enabled: true
  governor: true            # time-scale a reference the road or the load margins cannot carry
  friction_use: 0.9         # share of the tyre's peak friction mu_s / theta a wheel may use
  mu_peak: 0.0              # peak friction on theta = 1; 0: the tyre model's mu_s
  slip_onset_mps: 0.1       # TCS / ABS: slip in the torque's direction where the cap starts falling
  slip_band_mps: 0.15       # ... and over which it falls to zero
  load_margin: 0.3          # share of each static wheel / caster load the guard keeps
  guard_time_s: 0.15
  load_filter_hz: 5.0       # low-pass of the measured specific force for the load transfer
  max_delay_s: 10.0
  catch_up: 0.2             # behind the clock the reference may run up to 1.2x
  rate_change_per_s: 0.3      # the governor eases the reference in: 1/s left 0.11 m on an infeasible circle, 0.3/s 0.014 m
  mass_kg: 0.0              # chair with its occupant [kg]; 0: platform.m_kg (the nominal 75 kg occupant)

motor:                      # DC motor and driver, referred to the wheel
  supply_V: 24.0
  torque_constant_NmpA: 1.6
  back_emf_Vsprad: 1.6
  resistance_ohm: 0.3
  current_limit_A: 40.0

safety:
  obstacle_stop_m: 0.5
  over_temperature_C: 65.0  # 60-70 deg C, below the 100 deg C insulation rating
  temperature_hysteresis_C: 5.0
  accel_limit_mps2: 1.0
  emergency_decel_mps2: 2.0
  speed_limit_mps: 1.0      # must be <= emergency_decel_mps2 * watchdog_stop_s
  yaw_rate_limit_radps: 1.0
  yaw_accel_limit_radps2: 2.0
  yaw_emergency_decel_radps2: 4.0
  command_timeout_s: 0.1
  watchdog_stop_s: 0.5
  loop_overrun_s: 0.05
  joystick_neutral: 0.05

sensors:                    # plausibility of finite readings; any breach latches a sensor
  max_wheel_speed_radps: 18.0       # fault (PWM stop, drive off) until the local reset
  max_wheel_accel_radps2: 600.0     # 1.5 x torque limit / wheel inertia; a larger encoder speed
  impact_mps2: 3.0                  # step needs an accelerometer axis changing by this much (a kerb)
  angle_tolerance_rad: 0.01         # encoder angle step vs the mean encoder speed
  max_tilt_rad: 0.5                 # roll and pitch
  max_body_rate_radps: 6.0          # each gyro axis
  max_specific_force_mps2: 39.24    # each accelerometer axis: its full scale (+-4 g); kerb impacts reach it
  window_s: 0.1                     # yaw vs gyro, encoder angles vs speeds over this
  yaw_tolerance_rad: 0.05
  max_sample_gap_s: 0.02            # longer gaps restart the comparisons
  timestamp_jitter_s: 0.005         # link backend: samples are stamped on arrival

hardware:
  backend: sim              # sim (internal plant) or link (a sub-controller over UDP)

local_reset:                # clears a latched over-temperature or sensor fault; local only,
  console: true             # no link frame carries it. console: 'reset' + Enter on stdin
  # fifo: /run/wheeltwin/reset              # a named pipe (created when missing): a line 'reset'
  # gpio_value: /sys/class/gpio/gpio17/value  # a button on a GPIO: a press is an edge to active
  gpio_active_low: false    # the GPIO reads 0 while the button is pressed

link:
  # key_file: /etc/wheeltwin/link.key   # 64 hex characters, mode 0600; enables the host link
  key_id: 1
  max_age_s: 0.1
  host:                     # commands in, telemetry out
    bind_host: 127.0.0.1
    bind_port: 47810
    peer_host: 127.0.0.1
    peer_port: 47811
  chair:                    # link backend: sensors in, actuation out
    bind_host: 127.0.0.1
    bind_port: 47812
    peer_host: 127.0.0.1
    peer_port: 47813

logging:                    # flight recorder (docs/log-format.md); --log FILE|DIR overrides path
  path: ""                  # a file, or a directory for flight-<UTC time>.wtlog; "": no log
  max_file_mb: 64.0         # a file is closed and the next begun at this size (~300 MB/h at 200 Hz)
  max_files: 0              # files kept, oldest deleted first (0: keep all)
  ring_records: 4096        # periods the writer thread may fall behind before records drop
