// The twin's step loop: physics at the model's timestep, the controller at its rate with a
// zero-order hold, logging at the log rate. The controller is called through the same
// ControlLoop the chair runs, and sees only measurements (plus the oracle if configured).
#pragma once

#include <atomic>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/sim/collision_monitor.hpp"
#include "wheeltwin/sim/sample.hpp"
#include "wheeltwin/sim/simulation.hpp"

namespace wheeltwin::sim {

/// Rates and length of a run.
struct TwinSchedule {
  double duration_s = 10.0;        ///< Simulated time after settling [s].
  double control_rate_hz = 200.0;  ///< Must divide the physics rate.
  double log_rate_hz = 100.0;      ///< Rounded to a whole number of physics steps.
  /// When set (SIGINT, SIGTERM), the run ends at the next log instant, after logging it.
  const std::atomic<bool>* stop = nullptr;
};

/// How a run ended.
struct TwinResult {
  bool diverged = false;
  bool tipped = false;       ///< The chair rolled or pitched past kTipAngle_rad.
  bool aborted = false;      ///< The driver ended the run (e.g. the HIL link was lost).
  bool interrupted = false;  ///< The schedule's stop flag ended the run.
  double t_end_s = 0.0;      ///< Last simulated time reached [s].
  const char* cause =
      nullptr;  ///< Divergence, tip-over or abort cause (static text), else nullptr.
  long control_steps = 0;
  long control_errors = 0;     ///< Steps whose status was an error (zero torque held).
  int first_error_status = 0;  ///< First error status seen (control::Status as int).
  double first_error_t_s = -1.0;
};

/// Roll or pitch beyond which the chair counts as tipped over and the run ends [rad].
inline constexpr double kTipAngle_rad = 45.0 * 3.14159265358979323846 / 180.0;

/// The oracle channel: ground truth for studies and tests.
control::Oracle make_oracle(const Simulation& sim) noexcept;
/// The same from contact quantities already read this instant.
control::Oracle make_oracle(const Simulation& sim, const contact::WheelContact& wheels) noexcept;

/// What drives the plant in the twin loop: a controller called at each control instant and
/// the torque held on the motors during each physics step. No method may allocate or throw.
class TwinDriver {
 public:
  virtual ~TwinDriver() = default;
  /// Once, before the first control instant, with the ground truth at t = 0.
  virtual void start(const control::Oracle& truth) noexcept = 0;
  /// The control period at t_s. Returns the period's control::Status; setting *abort_cause
  /// (static text) ends the run after this instant.
  virtual control::Status control(double t_s, const control::Oracle& truth,
                                  const control::Reference& ref,
                                  const char** abort_cause) noexcept = 0;
  /// Torque [right, left] [N m] for the physics step that starts now.
  virtual Eigen::Vector2d begin_step() noexcept = 0;
  /// After each physics step of dt_s [s].
  virtual void end_step(double dt_s) noexcept { (void)dt_s; }
  /// The controller's state estimate as of the last control instant (left absent when the
  /// driver runs no model-based estimator).
  virtual void estimate(EstimateSample* out) const noexcept { out->present = false; }
  /// The controller's traction stage when this driver can see it and it is on, else nullptr.
  virtual const control::TractionStage* traction() const noexcept { return nullptr; }
};

/// Called once per control period, after the driver decided (the flight recorder's hook).
/// Must not allocate or throw.
class PeriodHook {
 public:
  virtual ~PeriodHook() = default;
  /// The period at t_s: ground truth and reference at that instant, the period's status and
  /// the wheel torque [right, left] [N m] held from now on.
  virtual void on_period(double t_s, const control::Oracle& truth, const control::Reference& ref,
                         control::Status status, const Eigen::Vector2d& torque_Nm) noexcept = 0;
};

/// What watches a run besides its sample sink; each may be null. Neither may allocate.
struct TwinObservers {
  PeriodHook* period = nullptr;            ///< Sees every control period (flight recorder).
  CollisionMonitor* collisions = nullptr;  ///< Sees the contacts of every physics step.
};

/// Runs the loop from the simulation's current (reset) state with driver. Never allocates;
/// sink, driver and observers must not.
TwinResult run_twin(Simulation& sim, TwinDriver& driver,
                    const control::ReferenceTrajectory& reference, const TwinSchedule& schedule,
                    SampleSink& sink, const TwinObservers& observers = {}) noexcept;

/// The same with the library's ControlLoop as the driver (torque held over each period).
TwinResult run_twin(Simulation& sim, control::ControlLoop& controller,
                    const control::ReferenceTrajectory& reference, const TwinSchedule& schedule,
                    SampleSink& sink, const TwinObservers& observers = {}) noexcept;

}  // namespace wheeltwin::sim
