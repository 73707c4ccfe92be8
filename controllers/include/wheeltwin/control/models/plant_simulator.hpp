// A closed-loop test harness on the reduced plants: the pose kinematics of the axle
// midpoint P integrated together with the no-slip or the slip model, RK4 at a fine step
// between control periods, producing the chair's Measurements and the twin's Oracle.
#pragma once

#include <functional>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/lugre.hpp"
#include "wheeltwin/control/models/no_slip_model.hpp"
#include "wheeltwin/control/models/slip_model.hpp"
#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control::models {

/// Which reduced plant the simulator integrates.
enum class PlantKind {
  kNoSlip,  ///< The dissertation, ch. 3.2: wheels roll without slip, state [v, w].
  kSlip,    ///< The dissertation, ch. 3.3: six-state LuGre slip model.
};

/// Set-up of a PlantSimulator.
struct PlantOptions {
  PlantKind kind = PlantKind::kNoSlip;
  double step_s = 0.001;       ///< Largest RK4 step [s]; shortened while a wheel slides fast.
  double mass_scale = 1.0;     ///< Plant body mass (m - 2 m_w) = nominal x this [-] (mismatch).
  double inertia_scale = 1.0;  ///< Plant yaw inertia I = nominal x this [-] (mismatch).
  Eigen::Vector2d theta = Eigen::Vector2d::Ones();  ///< Road condition [right, left] [-].
  lugre::Params tyre{};                             ///< Tyre of the slip plant.
  double caster_wheelbase_m = 0.47;  ///< Caster-to-drive-axle distance for static loads [m]
                                     ///< (models/README.md: 0.47 m).
  Eigen::Vector2d normal_load_N =
      Eigen::Vector2d::Zero();  ///< Drive-wheel loads [N]; zero means the static split.
};

/// Simulates one platform. The controller is configured with the nominal PlatformParams; the
/// plant uses them scaled by the mismatch options. advance() does not allocate.
class PlantSimulator {
 public:
  /// nominal: the platform the controller believes in; options: plant kind and mismatch.
  PlantSimulator(const PlatformParams& nominal, const PlantOptions& options);

  /// Puts P at pose_P (x [m], y [m], th [rad]) with body speeds eta [m/s, rad/s] at time t_s,
  /// wheels rolling without slip, bristles relaxed, wheel angles zero; the AHRS yaw is zero
  /// at this heading.
  void reset(const Eigen::Vector3d& pose_P, const Eigen::Vector2d& eta = Eigen::Vector2d::Zero(),
             double t_s = 0.0) noexcept;
  /// Integrates duration_s [s] with the wheel torques tau_Nm [N m] held.
  void advance(const Eigen::Vector2d& tau_Nm, double duration_s) noexcept;

  /// Sensor readings now: encoder angles and speeds, AHRS yaw th - th0, gyro z = w, and the
  /// specific force at P [v', v w, g] from the last advance() torque.
  Measurements measurements() const noexcept;
  /// Ground truth now: pose of P, eta, bristles, normal loads, theta.
  Oracle oracle() const noexcept;

  double t_s() const noexcept { return t_s_; }
  const Eigen::Vector3d& pose_P() const noexcept { return pose_; }
  Eigen::Vector2d eta() const noexcept;
  Eigen::Vector2d wheel_speed_radps() const noexcept;
  /// Slip state [w_r, w_l, w, v, z_r, z_l] (for the no-slip plant: rolling wheels, z = 0).
  SlipModel::State slip_state() const noexcept;
  /// Platform parameters of the plant (after the mismatch scaling).
  const PlatformParams& plant_params() const noexcept { return plant_; }
  const PlantOptions& options() const noexcept { return opt_; }
  const NoSlipModel& no_slip_model() const noexcept { return no_slip_; }
  const SlipModel& slip_model() const noexcept { return slip_; }

 private:
  // integrated state: pose of P, wheel angles, then the model state
  using Full = Eigen::Matrix<double, 11, 1>;
  Full derivative(const Full& s, const Eigen::Vector2d& tau_Nm) const noexcept;
  // estimate of the fastest tyre eigenvalue now [1/s] (0 for the no-slip plant)
  double stiffness_per_s() const noexcept;
  static constexpr double kMaxStiffStep = 1.0;  // largest h x stiffness of one RK4 step [-]

  PlantOptions opt_;
  PlatformParams plant_;
  NoSlipModel no_slip_;
  SlipModel slip_;
  Full s_ = Full::Zero();
  Eigen::Vector3d pose_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d tau_Nm_ = Eigen::Vector2d::Zero();
  double th0_ = 0.0;
  double t_s_ = 0.0;
};

/// How a closed-loop run went.
struct ClosedLoopResult {
  int steps = 0;        ///< Control periods run.
  int error_steps = 0;  ///< Periods whose status was an error.
  Status first_error = Status::kOk;
};

/// Called once per control period after the step, before the plant advances.
using StepCallback = std::function<void(double t_s, const Reference& ref, const Command& cmd,
                                        const PlantSimulator& plant)>;

/// Runs loop against plant for duration_s [s] from the plant's current time: each period reads
/// measurements and oracle, evaluates ref at the plant time, steps the loop, calls on_step
/// (may be empty) and advances the plant by 1 / rate_hz with the command's torque. The loop
/// must already be configured and reset. Allocates nothing per period beyond what on_step does.
ClosedLoopResult run_closed_loop(ControlLoop& loop, const ReferenceTrajectory& ref,
                                 PlantSimulator& plant, double duration_s,
                                 const StepCallback& on_step = {});

}  // namespace wheeltwin::control::models
