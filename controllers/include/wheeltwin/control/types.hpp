// Plain data exchanged between the chair (or the twin) and the controller library.
// Every quantity is SI; the unit is in the name or in the field comment. Wheel pairs are
// ordered [right, left] everywhere.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace wheeltwin::control {

/// Result of a control step. Negative values are errors: the command then holds zero
/// torque. Positive values are warnings: the command is valid but was modified.
enum class Status : int {
  kOk = 0,                 ///< Command computed normally.
  kSaturated = 1,          ///< Command valid, but clipped by a torque or rate limit.
  kNonFiniteInput = -1,    ///< A measurement or reference held NaN or infinity.
  kStaleInput = -2,        ///< Measurement time did not advance, or is too old.
  kNotReady = -3,          ///< step() was called before a successful reset().
  kInvalidParameter = -4,  ///< Configuration out of range (reported by configure/reset).
  kNumericalFailure = -5,  ///< The law produced a non-finite value; torque forced to zero.
  kUnknownLaw = -6,        ///< The requested controller name is not in the library.
  kMissingOracle = -7,     ///< The law was told to use oracle states, but none were given.
};

/// Short lower-case name of a status ("ok", "saturated", "non_finite_input", ...).
const char* to_string(Status status) noexcept;

/// True for kOk and kSaturated: the command may be applied.
constexpr bool is_usable(Status status) noexcept {
  return static_cast<int>(status) >= 0;
}

/// True for a finite x > 0: the rule of every positive parameter of the library and the runtime.
inline bool positive_finite(double x) noexcept {
  return std::isfinite(x) && x > 0.0;
}

/// Constant parameters of the differential-drive platform, in the dissertation's symbols
/// (the dissertation, ch. 3). All values must be positive (d may be zero or negative).
struct PlatformParams {
  double m_kg = 0.0;    ///< Total mass m = m_c + 2 m_w [kg].
  double m_w_kg = 0.0;  ///< Mass of one drive wheel [kg].
  double I_kgm2 = 0.0;  ///< Dissertation yaw inertia I = I_c + 2 I_m + 2 m_w (d^2 + R^2) [kg m^2].
  double I_w_kgm2 =
      0.0;           ///< Drive-wheel spin inertia about its axle, motor armature included [kg m^2].
  double R_m = 0.0;  ///< Half track: half the distance between drive-wheel centres [m].
  double r_m = 0.0;  ///< Drive-wheel rolling radius [m].
  double d_m = 0.0;  ///< Distance of the body centre of mass C ahead of the axle midpoint P [m].
  double g_mps2 = 9.81;  ///< Gravitational acceleration [m/s^2].
  /// Height of the whole chair's centre of mass (wheels and occupant included) above the
  /// floor [m]; 0 when unknown. Used for load transfer (the model-based estimator).
  double h_cg_m = 0.0;
  /// Distance from the drive axle to the caster contacts along the heading [m]; 0 when
  /// unknown. Used for load transfer (the model-based estimator).
  double wheelbase_m = 0.0;
};

/// What the chair's sensors give at one control instant.
struct Measurements {
  double t_s = 0.0;  ///< Sample time [s], monotonic.
  Eigen::Vector2d wheel_angle_rad =
      Eigen::Vector2d::Zero();  ///< Encoder angles [right, left] [rad].
  Eigen::Vector2d wheel_speed_radps =
      Eigen::Vector2d::Zero();  ///< Encoder speeds [right, left] [rad/s].
  Eigen::Vector3d accel_body_mps2 =
      Eigen::Vector3d::Zero();  ///< IMU specific force, chassis frame (x forward, z up) [m/s^2].
  Eigen::Vector3d gyro_body_radps =
      Eigen::Vector3d::Zero();  ///< IMU angular rate, chassis frame [rad/s].
  Eigen::Vector3d rpy_rad =
      Eigen::Vector3d::Zero();  ///< AHRS roll, pitch, yaw; yaw relative to the start heading [rad].
  Eigen::Vector4d range_m =
      Eigen::Vector4d::Constant(6.0);  ///< Four forward ultrasound ranges, clamped to [0.2, 6] [m].
};

/// True when the sample time, encoders, IMU and AHRS readings are all finite (the ranges are
/// the safety supervisor's to judge).
inline bool all_finite(const Measurements& m) noexcept {
  return std::isfinite(m.t_s) && m.wheel_angle_rad.allFinite() && m.wheel_speed_radps.allFinite() &&
         m.accel_body_mps2.allFinite() && m.gyro_body_radps.allFinite() && m.rpy_rad.allFinite();
}

/// Ground truth that only the twin knows. Laws use it only when configured to (studies,
/// tests); on the chair it is absent.
struct Oracle {
  Eigen::Vector3d pose_P =
      Eigen::Vector3d::Zero();  ///< Axle midpoint x [m], y [m], heading [rad] in the world.
  Eigen::Vector2d eta = Eigen::Vector2d::Zero();  ///< Body speed v [m/s] and yaw rate w [rad/s].
  Eigen::Vector2d bristle_m = Eigen::Vector2d::Zero();  ///< LuGre bristle states [z_r, z_l] [m].
  Eigen::Vector2d normal_load_N =
      Eigen::Vector2d::Zero();                      ///< Drive-wheel normal loads [right, left] [N].
  Eigen::Vector2d theta = Eigen::Vector2d::Ones();  ///< Road condition under each wheel [-].
};

/// The reference chair at one instant: the pose of its axle midpoint P_r and the speeds and
/// their derivatives. The reference centre of mass C_r lies d ahead of P_r on the heading.
struct Reference {
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();      ///< x_r [m], y_r [m], th_r [rad] of P_r.
  Eigen::Vector2d eta = Eigen::Vector2d::Zero();       ///< v_r [m/s], w_r [rad/s].
  Eigen::Vector2d eta_dot = Eigen::Vector2d::Zero();   ///< v_r_dot [m/s^2], w_r_dot [rad/s^2].
  Eigen::Vector2d eta_ddot = Eigen::Vector2d::Zero();  ///< v_r_ddot [m/s^3], w_r_ddot [rad/s^3].
};

/// The estimated (or oracle) state a tracking law works on.
struct PlantState {
  Eigen::Vector3d pose_P = Eigen::Vector3d::Zero();             ///< x [m], y [m], th [rad] of P.
  Eigen::Vector2d eta = Eigen::Vector2d::Zero();                ///< v [m/s], w [rad/s].
  Eigen::Vector2d wheel_speed_radps = Eigen::Vector2d::Zero();  ///< [w_r, w_l] [rad/s].
  Eigen::Vector2d bristle_m = Eigen::Vector2d::Zero();          ///< [z_r, z_l] [m].
  Eigen::Vector2d normal_load_N = Eigen::Vector2d::Zero();      ///< [F_n,r, F_n,l] [N].
  Eigen::Vector2d theta = Eigen::Vector2d::Ones();              ///< Road condition per wheel [-].
};

/// Output of one control step.
struct Command {
  Eigen::Vector2d torque_Nm = Eigen::Vector2d::Zero();  ///< Wheel torques [right, left] [N m].
  Status status = Status::kNotReady;                    ///< Why the torque is what it is.
};

}  // namespace wheeltwin::control
