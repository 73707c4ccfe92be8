// Typed payloads of the link frames and their fixed-size encodings (little-endian, doubles
// as IEEE-754 bit patterns). decode_* check the length only: values are checked by whoever
// uses them (the safety supervisor rejects non-finite or out-of-range commands).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "wheeltwin/runtime/frame.hpp"

namespace wheeltwin::runtime {

/// Handshake challenge and its answer: a fresh random nonce.
struct HelloPayload {
  static constexpr FrameType kType = FrameType::kHello;
  static constexpr std::size_t kBytes = 16;
  std::uint64_t nonce = 0;           ///< Fresh random challenge.
  std::uint64_t sender_session = 0;  ///< Session id of the frame's sender (informative).
};

/// Host -> chair: the body speeds wanted in automatic mode.
struct CommandPayload {
  static constexpr FrameType kType = FrameType::kCommand;
  static constexpr std::size_t kBytes = 16;
  double v_mps = 0.0;    ///< Forward speed of P [m/s].
  double w_radps = 0.0;  ///< Yaw rate [rad/s], positive to the left.
};

/// Chair -> host: what the chair did in the last period.
struct TelemetryPayload {
  static constexpr FrameType kType = FrameType::kTelemetry;
  static constexpr std::size_t kBytes = 64;
  double t_s = 0.0;                       ///< Runtime clock [s].
  std::array<double, 2> pwm{50.0, 50.0};  ///< Applied PWM [right, left] [0, 100], 50 = stop.
  double v_mps = 0.0;                     ///< Estimated forward speed [m/s].
  double w_radps = 0.0;                   ///< Estimated yaw rate [rad/s].
  std::uint32_t faults = 0;               ///< SafetyFault bits.
  std::uint32_t mode = 0;                 ///< 0 manual, 1 automatic.
  std::int32_t control_status = 0;        ///< wheeltwin::control::Status of the last step.
  std::uint32_t drive_enabled = 0;        ///< 1 when drive power is on.
  double setpoint_v_mps = 0.0;            ///< Limited speed setpoint [m/s].
};

/// Sub-controller -> main controller: one sensor sample. There is deliberately no field for
/// the over-temperature reset: that reset is local to the main controller.
struct SensorPayload {
  static constexpr FrameType kType = FrameType::kSensors;
  static constexpr std::size_t kBytes = 8 * 21 + 2;
  std::array<double, 2> wheel_angle_rad{};    ///< Encoder angles [right, left] [rad].
  std::array<double, 2> wheel_speed_radps{};  ///< Encoder speeds [right, left] [rad/s].
  std::array<double, 3> accel_mps2{};         ///< IMU specific force, chassis frame [m/s^2].
  std::array<double, 3> gyro_radps{};         ///< IMU rate, chassis frame [rad/s].
  std::array<double, 3> rpy_rad{};            ///< AHRS roll, pitch, yaw [rad].
  std::array<double, 4> range_m{6, 6, 6, 6};  ///< Ultrasound ranges [m].
  std::array<double, 2> motor_temp_C{};       ///< Motor temperatures [right, left] [deg C].
  std::array<double, 2> joystick{};           ///< Joystick [x right, y forward] in [-1, 1].
  bool estop = false;                         ///< Emergency-stop button pressed.
  bool automatic = false;                     ///< Mode switch in the automatic position.
};

/// Main controller -> sub-controller: PWM and drive power.
struct ActuationPayload {
  static constexpr FrameType kType = FrameType::kActuation;
  static constexpr std::size_t kBytes = 17;
  std::array<double, 2> pwm{50.0, 50.0};  ///< PWM [right, left] [0, 100], 50 = stop.
  bool drive_enable = false;              ///< Motor driver power.
};

/// One sample of a reference trajectory as the host sends it: the pose of P_r and the body
/// speeds and accelerations the library's laws take (control::Reference; its eta_ddot is not
/// sent: no law of the library uses it, the runtime sets it to zero).
struct ReferenceSample {
  double t_s = 0.0;           ///< Trajectory time of the sample [s].
  double x_m = 0.0;           ///< x_r of P_r in the reference frame [m].
  double y_m = 0.0;           ///< y_r [m].
  double th_rad = 0.0;        ///< th_r [rad].
  double v_mps = 0.0;         ///< v_r [m/s].
  double w_radps = 0.0;       ///< w_r [rad/s], positive to the left.
  double a_mps2 = 0.0;        ///< dv_r/dt [m/s^2].
  double w_dot_radps2 = 0.0;  ///< dw_r/dt [rad/s^2].
};

/// Host -> chair: up to two samples of a reference trajectory the runtime's law follows
/// (trajectory mode, docs/link-protocol.md section 4). Every frame names its trajectory and
/// carries the trajectory's anchor, so any frame can start it.
struct ReferencePayload {
  static constexpr FrameType kType = FrameType::kReference;
  static constexpr std::size_t kBytes = 40 + 2 * 64;
  static constexpr std::uint8_t kVersion = 1;    ///< The layout this code writes and reads.
  static constexpr std::uint8_t kFlagFinal = 1;  ///< The frame's last sample ends the trajectory.
  static constexpr std::size_t kMaxSamples = 2;
  std::uint8_t version = kVersion;  ///< Payload layout version (a decoder refuses others).
  std::uint8_t count = 0;           ///< Samples used, 1 or 2.
  std::uint8_t flags = 0;           ///< kFlagFinal or 0.
  std::uint32_t trajectory_id = 0;  ///< Non-zero; a new id starts a new trajectory.
  double host_t_s = 0.0;            ///< Trajectory time at which the host sent the frame [s].
  std::array<double, 3> anchor{};   ///< Pose of P (x [m], y [m], th [rad]) in the reference
                                    ///< frame where the chair stands when the trajectory starts.
  std::array<ReferenceSample, kMaxSamples> samples{};  ///< In increasing time; count used.
};

/// Encodes p into out (at least P::kBytes); returns the number of bytes written.
std::size_t encode_payload(const HelloPayload& p, std::span<std::uint8_t> out) noexcept;
std::size_t encode_payload(const CommandPayload& p, std::span<std::uint8_t> out) noexcept;
std::size_t encode_payload(const TelemetryPayload& p, std::span<std::uint8_t> out) noexcept;
std::size_t encode_payload(const SensorPayload& p, std::span<std::uint8_t> out) noexcept;
std::size_t encode_payload(const ActuationPayload& p, std::span<std::uint8_t> out) noexcept;
std::size_t encode_payload(const ReferencePayload& p, std::span<std::uint8_t> out) noexcept;

/// Decodes the payload of a verified frame. False when the type or the length is wrong (a
/// ReferencePayload also when its version is not kVersion, its count not 1 or 2, or its
/// reserved byte not 0).
bool decode_payload(const Frame& f, HelloPayload* p) noexcept;
bool decode_payload(const Frame& f, CommandPayload* p) noexcept;
bool decode_payload(const Frame& f, TelemetryPayload* p) noexcept;
bool decode_payload(const Frame& f, SensorPayload* p) noexcept;
bool decode_payload(const Frame& f, ActuationPayload* p) noexcept;
bool decode_payload(const Frame& f, ReferencePayload* p) noexcept;

}  // namespace wheeltwin::runtime
