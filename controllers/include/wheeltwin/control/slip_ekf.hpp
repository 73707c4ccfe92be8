// A model-based state estimator for the slip laws: an extended Kalman filter over the
// platform, wheel and bristle states of the slip model (the dissertation, ch. 3.3), sensor
// biases, body disturbances and the road condition theta, fusing the encoders, the gyro, the
// accelerometer and the AHRS yaw. Normal loads come from the estimated accelerations, the
// AHRS attitude and the chair's geometry (load transfer, load_transfer.hpp). See
// docs/estimator.md for the model, the noise parameters and the measured figures.
#pragma once

#include <Eigen/Core>

#include "wheeltwin/control/kalman_filter.hpp"
#include "wheeltwin/control/load_transfer.hpp"
#include "wheeltwin/control/lugre.hpp"
#include "wheeltwin/control/models/slip_model.hpp"
#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control {

/// Configuration of a SlipEkf. Measurement noise is the standard deviation of one sample;
/// process noise is the standard deviation of a white-noise rate, so that over a period dt the
/// state's variance grows by (noise^2 dt).
struct SlipEkfConfig {
  // measurement noise, one sample
  double encoder_noise_radps = 0.02;  ///< Encoder wheel speed [rad/s].
  double gyro_noise_radps = 0.01;     ///< Gyro yaw rate [rad/s].
  double accel_noise_mps2 = 0.1;      ///< Accelerometer x and y [m/s^2].
  double yaw_noise_rad = 0.02;        ///< AHRS yaw, white part [rad].
  // sensor timing and the AHRS's slow yaw error
  /// The encoder speed is the count difference over this window ending at the sample [s],
  /// corrected to first order (w - window / 2 w'); 0 (default): taken as the speed now. Off
  /// for the twin's chair: the tyre mode (about 900 1/s) is far faster than a 5 ms window,
  /// so the first-order term is wrong there (docs/estimator.md).
  double encoder_window_s = 0.0;
  /// Age of the gyro and accelerometer samples when they reach the filter [s] (the UM6's
  /// 6 ms poll plus half its 500 Hz sample period); 0: current.
  double imu_latency_s = 0.007;
  /// Standard deviation of the AHRS yaw's slow error (the magnetometer calibration's
  /// heading-dependent residual) [rad]; a first-order Gauss-Markov state.
  double ahrs_yaw_error_sigma_rad = 0.035;
  double ahrs_yaw_error_time_s = 10.0;  ///< Its correlation time (the magnetometer's pull) [s].
  // process noise, white rates
  double wheel_accel_noise = 5.0;    ///< Unmodelled wheel acceleration [rad/s^2 sqrt(s)].
  double body_accel_noise = 0.05;    ///< Unmodelled body acceleration [m/s^2 sqrt(s)].
  double yaw_accel_noise = 0.05;     ///< Unmodelled yaw acceleration [rad/s^2 sqrt(s)].
  double bristle_rate_noise = 1e-3;  ///< Unmodelled bristle rate [m/s sqrt(s)].
  double heading_rate_noise = 1e-3;  ///< Heading [rad/s sqrt(s)].
  double gyro_bias_walk = 1e-4;      ///< Gyro bias random walk [rad/s / sqrt(s)].
  double accel_bias_walk = 2e-3;     ///< Accelerometer bias random walk [m/s^2 / sqrt(s)].
  double disturbance_walk = 0.1;     ///< Body and yaw disturbance walk [m/s^3 sqrt(s)].
  double theta_walk = 0.5;           ///< Road condition random walk [1 / sqrt(s)].
  // initial uncertainty
  double initial_speed_sigma_mps = 0.05;   ///< v and w x R at start [m/s].
  double initial_gyro_bias_sigma = 0.02;   ///< Gyro bias at start [rad/s].
  double initial_gyro_scale_sigma = 0.02;  ///< Gyro scale-factor error at start [-].
  double initial_accel_bias_sigma = 0.2;   ///< Accelerometer bias at start [m/s^2].
  double initial_disturbance_sigma = 0.5;  ///< Disturbances at start [m/s^2, rad/s^2].
  // road condition
  double theta_prior = 1.0;        ///< Prior road condition, the value held when unexcited [-].
  double theta_prior_sigma = 1.0;  ///< Prior standard deviation; the variance never exceeds it.
  double theta_min = 0.2;          ///< Lower clamp of the estimate [-] (> 0).
  double theta_max = 10.0;         ///< Upper clamp of the estimate [-].
  /// theta is updated only while a tyre uses more than this share of the friction the road
  /// may have, sigma0 |z| (theta + 2 sigma_theta) / h(v_s) (1 = sliding at the slippery end
  /// of the belief) [-]; otherwise its gain is zeroed (a consider update) and it holds.
  double theta_gate = 0.5;
  /// Slide detection: the wheels' mean slip speed measured without the tyre model, r times the
  /// encoders' mean speed minus the body speed the accelerometer integrates (bias, gravity and
  /// lever arm removed), high-passed with this time constant [s] so that a residual bias
  /// cannot build up.
  double slide_time_s = 0.2;
  /// Above this measured slip speed [m/s] the tyres slide: they give all the friction the road
  /// has, so theta is measured as h(v_s) (F_n,r + F_n,l) / |F_r + F_l| (a pseudo-measurement,
  /// the forces from the wheels' equation below); 0 (default) switches the detector off: on
  /// the chair sensors it still reads T5.1's turn-in as a slide and the filter breaks down
  /// (docs/estimator.md); 0.1 is the value measured on the ice cases.
  double slide_slip_mps = 0.0;
  /// Low-pass time constant of the tyre forces the slide detector takes from the wheels' own
  /// equation, I_w w' = tau - r F (encoder differences and the applied torque) [s].
  double slide_force_time_s = 0.05;
  /// Relative standard deviation of that theta measurement (h over the Stribeck range, the
  /// bristle estimate's error) [-].
  double slide_theta_rel_sigma = 0.15;
  /// Share of the roll moment on the drive axle (load_transfer.hpp); 0: its static share.
  double roll_share = 0.0;
  /// Accelerometer position relative to P in the chassis frame (x ahead, y left) [m].
  Eigen::Vector2d imu_position_m = Eigen::Vector2d::Zero();
  /// Tyre model; the ControlLoop replaces it with the slip law's own when the law has one.
  lugre::Params tyre{};
};

/// One estimate with its variances.
struct SlipEkfEstimate {
  double v_mps = 0.0;        ///< Body speed [m/s].
  double w_radps = 0.0;      ///< Yaw rate [rad/s].
  double heading_rad = 0.0;  ///< Heading since reset, the AHRS yaw's zero [rad].
  /// The AHRS yaw brought forward over its latency with the estimated yaw rate, yaw +
  /// imu_latency_s w [rad] (the AHRS yaw's zero): the heading the odometry integrates with.
  double ahrs_heading_rad = 0.0;
  double ahrs_yaw_error_rad = 0.0;                              ///< Slow AHRS yaw error [rad].
  Eigen::Vector2d wheel_speed_radps = Eigen::Vector2d::Zero();  ///< [w_r, w_l] [rad/s].
  Eigen::Vector2d slip_speed_mps = Eigen::Vector2d::Zero();     ///< [v_sr, v_sl] [m/s].
  Eigen::Vector2d bristle_m = Eigen::Vector2d::Zero();          ///< [z_r, z_l] [m].
  Eigen::Vector2d normal_load_N = Eigen::Vector2d::Zero();      ///< [F_n,r, F_n,l] [N].
  double theta = 1.0;                                           ///< Road condition [-].
  double gyro_bias_radps = 0.0;                                 ///< Gyro z bias [rad/s].
  Eigen::Vector2d accel_bias_mps2 = Eigen::Vector2d::Zero();    ///< Accelerometer x, y bias.
  /// Unmodelled body accelerations [v' m/s^2, w' rad/s^2] (casters, slopes, mismatch).
  Eigen::Vector2d disturbance = Eigen::Vector2d::Zero();
  // variances of the fields above
  double v_var = 0.0;                                         ///< [(m/s)^2].
  double w_var = 0.0;                                         ///< [(rad/s)^2].
  double heading_var = 0.0;                                   ///< [rad^2].
  Eigen::Vector2d slip_speed_var = Eigen::Vector2d::Zero();   ///< [(m/s)^2].
  Eigen::Vector2d bristle_var = Eigen::Vector2d::Zero();      ///< [m^2].
  Eigen::Vector2d normal_load_var = Eigen::Vector2d::Zero();  ///< [N^2].
  double theta_var = 0.0;                                     ///< [-].
  double gyro_bias_var = 0.0;                                 ///< [(rad/s)^2].
  Eigen::Vector2d accel_bias_var = Eigen::Vector2d::Zero();   ///< [(m/s^2)^2].
  double friction_use = 0.0;   ///< Largest share of available friction in use [-].
  bool theta_updated = false;  ///< True when the last update moved theta (excited).
  /// The wheels' mean slip speed measured by the slide detector (encoders against the
  /// accelerometer, high-passed) [m/s].
  double slide_slip_mps = 0.0;
  bool sliding = false;  ///< True when the slide detector measured theta in the last update.
  double nis = 0.0;      ///< Normalised innovation squared of the last update [-].
};

/// The slip-model EKF. configure() validates; reset() and update() never allocate or throw.
///
/// State x (15): [w_r, w_l, w, v, z_r, z_l] (the slip model's order), heading th, gyro bias
/// b_g, accelerometer biases b_ax, b_ay, disturbances d_v, d_w, road condition theta, the
/// AHRS yaw's slow error e_y (a Gauss-Markov state) and the gyro's scale-factor error s_g.
/// Process: the slip model's ODE with the applied torques and the estimated loads, plus
/// v' += d_v, w' += d_w, th' = w; biases, disturbances and theta are random walks. It is
/// discretised over each period by one matrix exponential of the augmented Jacobian
/// [[A, f], [0, 0]] dt of the slip block and the columns that drive it (disturbances, theta),
/// which gives both the transition Phi = e^(A dt) and the exponential-Euler state step (exact
/// for a linear model, stable for the stiff tyre); the heading integrates w by the trapezoid
/// rule.
/// Measurements (6): encoder speeds (the mean over their count window), gyro yaw rate
/// (w_y sin(roll) + w_z cos(roll)) / cos(pitch) = (1 + s_g) w + b_g and accelerometer x and y at
/// the IMU position with gravity from the AHRS roll and pitch (both as of imu_latency_s ago), and
/// the AHRS yaw = th + e_y. theta is updated only while a tyre uses more than theta_gate of the
/// friction the estimate says the road has, or, through a pseudo-measurement, while the slide
/// detector (encoders against the accelerometer, independent of the tyre model) sees the
/// tyres slide.
class SlipEkf {
 public:
  static constexpr int kN = 15, kM = 6;
  static constexpr int kWheelR = 0, kWheelL = 1, kYawRate = 2, kSpeed = 3, kBristleR = 4,
                       kBristleL = 5, kHeading = 6, kGyroBias = 7, kAccelBiasX = 8, kAccelBiasY = 9,
                       kDistV = 10, kDistW = 11, kTheta = 12, kYawError = 13, kGyroScale = 14;
  using Filter = KalmanFilter<kN, kM>;
  using StateVector = Filter::StateVector;
  using StateMatrix = Filter::StateMatrix;

  /// Needs h_cg_m and wheelbase_m in platform. Returns kInvalidParameter for a bad value.
  Status configure(const PlatformParams& platform, const lugre::Params& tyre,
                   const SlipEkfConfig& config) noexcept;
  /// Forgets the estimate: the next update() starts from its measurement (wheel speeds,
  /// rolling body speeds, relaxed bristles, zero biases, the theta prior).
  void reset() noexcept;
  /// One period: meas is the new sample, applied_torque_Nm the torque held over the period
  /// that ends now, dt_s [s] its length (> 0). Fills eta, wheel speeds, bristles, loads and
  /// theta of *state when state is not null. Returns kOk, or kNumericalFailure when the
  /// filter broke down (a singular update, a non-finite covariance, or a speed above 1000
  /// rad/s or m/s); it then restarts from the next measurement.
  Status update(const Measurements& meas, const Eigen::Vector2d& applied_torque_Nm, double dt_s,
                PlantState* state) noexcept;

  const SlipEkfEstimate& estimate() const noexcept { return est_; }
  const StateVector& x() const noexcept { return kf_.x(); }
  const StateMatrix& P() const noexcept { return kf_.P(); }
  const SlipEkfConfig& config() const noexcept { return cfg_; }

  /// The continuous model x' = f(x) and its Jacobian A = df/dx for wheel torques tau_Nm and
  /// normal loads normal_load_N (inputs). Public for tests.
  void dynamics(const StateVector& x, const Eigen::Vector2d& tau_Nm,
                const Eigen::Vector2d& normal_load_N, StateVector* f, StateMatrix* A) noexcept;

 private:
  using MeasVector = Filter::MeasVector;
  void initialise(const Measurements& meas) noexcept;
  // the gyro's and accelerometer x, y rows without bias and gravity: w, a_x, a_y
  Eigen::Vector3d imu_model(const StateVector& x, const StateVector& f) const noexcept;
  void publish(PlantState* state) noexcept;
  Eigen::Vector2d loads_from(const StateVector& x, const StateVector& f, double roll_rad,
                             double pitch_rad) const noexcept;
  // the slide detector's step; returns true when it measured theta
  bool detect_slide(const Measurements& meas, const Eigen::Vector2d& applied_torque_Nm,
                    double dt_s) noexcept;

  PlatformParams p_{};
  SlipEkfConfig cfg_{};
  LoadGeometry geometry_{};
  models::SlipModel model_;
  Filter kf_;
  StateMatrix Qc_ = StateMatrix::Zero();  // continuous process noise densities
  Eigen::Matrix<double, kM, kM> R_ = Eigen::Matrix<double, kM, kM>::Zero();
  Eigen::Vector2d loads_N_ = Eigen::Vector2d::Zero();
  // model values of the gyro's and accelerometer's rows at the last estimate (no bias, no
  // gravity): the delayed samples are compared with them
  Eigen::Vector3d imu_model_last_ = Eigen::Vector3d::Zero();
  StateVector f_ = StateVector::Zero();  // model rates at the estimate
  StateMatrix A_ = StateMatrix::Zero();  // Jacobian at the estimate
  SlipEkfEstimate est_{};
  // slide detector: its measured slip speed and the encoders' mean rim speed of the last sample
  double slide_slip_mps_ = 0.0;
  double rim_speed_last_mps_ = 0.0;
  double slide_accel_bias_mps2_ = 0.0;  // the accelerometer x bias before the slide
  double slide_time_s_ = 0.0;           // how long the slide has lasted [s]
  Eigen::Vector2d wheel_speed_last_radps_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d force_lp_N_ = Eigen::Vector2d::Zero();  // tyre forces, the wheels' equation
  bool initialised_ = false;
};

}  // namespace wheeltwin::control
