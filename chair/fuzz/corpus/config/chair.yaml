# Example configuration of the chair's runtime, wheeltwin-controller.
# Every key is optional; the values shown are the defaults.
controller:
  type: kanayama            # a law of the controller library
  gains:                    # the law's GainSpec names; best_gains.yaml from `wheeltwin tune`
    k_x: 1.5                # can be layered on top with --gains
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

loop:
  rate_hz: 200.0
  torque_limit_Nm: 60.0
  torque_rate_limit_Nmps: 4000.0
  max_input_age_s: 0.05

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
  max_wheel_accel_radps2: 600.0     # 1.5 x torque limit / wheel inertia
  angle_tolerance_rad: 0.01         # encoder angle step vs the mean encoder speed
  max_tilt_rad: 0.5                 # roll and pitch
  max_body_rate_radps: 6.0          # each gyro axis
  max_specific_force_mps2: 30.0     # each accelerometer axis
  window_s: 0.1                     # yaw vs gyro, encoder angles vs speeds over this
  yaw_tolerance_rad: 0.05
  max_sample_gap_s: 0.02            # longer gaps restart the comparisons
  timestamp_jitter_s: 0.005         # link backend: samples are stamped on arrival

hardware:
  backend: sim              # sim (internal plant) or link (a sub-controller over UDP)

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
