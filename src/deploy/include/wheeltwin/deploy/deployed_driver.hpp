// The twin's deployed loop: each control period the twin reads the chair's sensors, builds
// the host's message from the scenario reference (trajectory mode: reference frames that
// keep the runtime's horizon buffer kLead_s ahead; velocity mode: its v_r, w_r at that time),
// lets the fault hook alter either, hands them to the chair runtime and holds the runtime's
// actuation on the plant through the DC motor model.
#pragma once

#include <array>
#include <cstdint>

#include "wheeltwin/deploy/chair_io.hpp"
#include "wheeltwin/deploy/fault_hook.hpp"
#include "wheeltwin/deploy/intervention_log.hpp"
#include "wheeltwin/deploy/runtime_port.hpp"
#include "wheeltwin/host/reference_stream.hpp"
#include "wheeltwin/sim/twin_loop.hpp"

namespace wheeltwin::deploy {

/// A sim::TwinDriver over a RuntimePort. Never allocates, never throws in the loop.
class DeployedDriver final : public sim::TwinDriver {
 public:
  /// hook may be null (no faults). sim, port and hook must outlive the driver.
  DeployedDriver(const sim::Simulation& sim, const ChairIoParams& io, RuntimePort& port,
                 FaultHook* hook) noexcept;

  /// How far ahead of its time the host streams reference samples [s] (trajectory mode).
  static constexpr double kLead_s = host::ReferenceStream::kLead_s;

  /// Trajectory mode from the next start() on: the host streams trajectory (not null; it
  /// must outlive the runs) sampled every period_s [s], anchored at the chair's initial pose
  /// of P anchor_P (the reference frame is the scenario's world). Set-up only.
  void stream_reference(const control::ReferenceTrajectory* trajectory,
                        const Eigen::Vector3d& anchor_P, double period_s) noexcept;

  /// Starts the runtime with the chair at rest at t = 0 (call after Simulation::reset).
  /// Set-up only; false and *error when the runtime does not come up.
  bool prepare(std::string* error);

  void start(const control::Oracle& truth) noexcept override;
  control::Status control(double t_s, const control::Oracle& truth, const control::Reference& ref,
                          const char** abort_cause) noexcept override;
  Eigen::Vector2d begin_step() noexcept override { return io_.begin_step(); }
  void end_step(double dt_s) noexcept override { io_.end_step(dt_s); }

  /// Every period's supervisor faults go to log from now on (null: none). log must outlive
  /// the driver's runs.
  void record_interventions(InterventionLog* log) noexcept { log_ = log; }

  const ChairIo& io() const noexcept { return io_; }
  /// Periods whose sample or command the fault hook withheld.
  std::uint64_t samples_withheld() const noexcept { return samples_withheld_; }
  std::uint64_t commands_withheld() const noexcept { return commands_withheld_; }
  /// The last period's sample and command as they reached the runtime (after the fault hook).
  const runtime::SensorSample& last_sample() const noexcept { return sample_; }
  bool last_sample_ok() const noexcept { return sample_ok_; }
  const runtime::MotionCommand& last_command() const noexcept { return command_; }
  bool last_command_sent() const noexcept { return command_sent_; }

 private:
  ChairIo io_;
  RuntimePort& port_;
  FaultHook* hook_;
  InterventionLog* log_ = nullptr;
  runtime::SensorSample sample_{};
  bool sample_ok_ = false;
  runtime::MotionCommand command_{};
  bool command_sent_ = false;
  std::uint64_t command_id_ = 0;
  std::uint64_t samples_withheld_ = 0;
  std::uint64_t commands_withheld_ = 0;
  // trajectory mode: the host's reference frames, as wheeltwin-host streams them
  host::ReferenceStream stream_{};
};

}  // namespace wheeltwin::deploy
