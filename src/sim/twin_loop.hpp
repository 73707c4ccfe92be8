// The twin's step loop: physics at the model's timestep, the controller at its rate with a
// zero-order hold, logging at the log rate. The controller is called through the same
// ControlLoop the chair runs, and sees only measurements (plus the oracle if configured).
#pragma once

#include "sim/sample.hpp"
#include "sim/simulation.hpp"
#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/trajectory/reference_trajectory.hpp"

namespace wheeltwin::sim {

/// Rates and length of a run.
struct TwinSchedule {
  double duration_s = 10.0;        ///< Simulated time after settling [s].
  double control_rate_hz = 200.0;  ///< Must divide the physics rate.
  double log_rate_hz = 100.0;      ///< Rounded to a whole number of physics steps.
};

/// How a run ended.
struct TwinResult {
  bool diverged = false;
  bool tipped = false;          ///< The chair rolled or pitched past kTipAngle_rad.
  double t_end_s = 0.0;         ///< Last simulated time reached [s].
  const char* cause = nullptr;  ///< Divergence cause (static text), else nullptr.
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

/// Runs the loop from the simulation's current (reset) state. Never allocates; sink must not.
TwinResult run_twin(Simulation& sim, control::ControlLoop& controller,
                    const control::ReferenceTrajectory& reference, const TwinSchedule& schedule,
                    SampleSink& sink) noexcept;

}  // namespace wheeltwin::sim
