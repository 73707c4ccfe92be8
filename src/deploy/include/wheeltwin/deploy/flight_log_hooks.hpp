// The twin's flight recorder: a sim::PeriodHook per kind of run that fills the runtime's
// flight-log record (runtime/flight_recorder.hpp) from what the twin knows each control
// period, with the twin's ground truth appended, so that real and simulated runs are read by
// the same tools. Plain runs: the library's ControlLoop on the twin's sensors (no supervisor,
// no PWM). SIL: the in-process runtime's own step report. HIL: what crossed the link (the
// sample sent, the command, the actuation received); the runtime's internals come from the
// controller's own log, merged in after the run (runtime_log_merge.hpp).
#pragma once

#include "wheeltwin/deploy/deployed_driver.hpp"
#include "wheeltwin/deploy/logged_actuation_driver.hpp"
#include "wheeltwin/deploy/sil_runtime.hpp"
#include "wheeltwin/runtime/flight_recorder.hpp"
#include "wheeltwin/scenario/scenario.hpp"
#include "wheeltwin/sim/simulation.hpp"
#include "wheeltwin/sim/twin_loop.hpp"

namespace wheeltwin::deploy {

/// Plain runs: sim's sensors and controller's state each period.
class PlainLogHook final : public sim::PeriodHook {
 public:
  PlainLogHook(const sim::Simulation& sim, const control::ControlLoop& controller,
               runtime::FlightRecorder& recorder) noexcept
      : sim_(sim), controller_(controller), recorder_(recorder) {}
  void on_period(double t_s, const control::Oracle& truth, const control::Reference& ref,
                 control::Status status, const Eigen::Vector2d& torque_Nm) noexcept override;

 private:
  const sim::Simulation& sim_;
  const control::ControlLoop& controller_;
  runtime::FlightRecorder& recorder_;
  std::uint64_t cycle_ = 0;
};

/// SIL and HIL runs: driver's I/O, and for SIL (sil not null) the runtime's step report.
class DeployedLogHook final : public sim::PeriodHook {
 public:
  DeployedLogHook(const DeployedDriver& driver, const SilRuntime* sil,
                  runtime::FlightRecorder& recorder) noexcept
      : driver_(driver), sil_(sil), recorder_(recorder) {}
  void on_period(double t_s, const control::Oracle& truth, const control::Reference& ref,
                 control::Status status, const Eigen::Vector2d& torque_Nm) noexcept override;

 private:
  const DeployedDriver& driver_;
  const SilRuntime* sil_;
  runtime::FlightRecorder& recorder_;
  std::uint64_t cycle_ = 0;
};

/// Open-loop replays: the twin's sensors, the logged actuation as it was applied (PWM and
/// drive power with the motor currents, or the held torque), no estimate and no law.
class OpenLoopLogHook final : public sim::PeriodHook {
 public:
  OpenLoopLogHook(const sim::Simulation& sim, const LoggedActuationDriver& driver, bool pwm,
                  runtime::FlightRecorder& recorder) noexcept
      : sim_(sim), driver_(driver), pwm_(pwm), recorder_(recorder) {}
  void on_period(double t_s, const control::Oracle& truth, const control::Reference& ref,
                 control::Status status, const Eigen::Vector2d& torque_Nm) noexcept override;

 private:
  const sim::Simulation& sim_;
  const LoggedActuationDriver& driver_;
  bool pwm_;
  runtime::FlightRecorder& recorder_;
  std::uint64_t cycle_ = 0;
};

/// The identity a twin log's header carries: source "twin", "twin-sil" or "twin-hil"; the
/// scenario's file and text as the configuration (plain runs), or the runtime configuration
/// a deployed run used with the scenario in the extra entries.
runtime::LogIdentity twin_log_identity(const scenario::Scenario& s);

}  // namespace wheeltwin::deploy
