#include "wheeltwin/deploy/deployed_driver.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::deploy {

DeployedDriver::DeployedDriver(const sim::Simulation& sim, const ChairIoParams& io,
                               RuntimePort& port, FaultHook* hook) noexcept
    : io_(sim, io), port_(port), hook_(hook) {}

bool DeployedDriver::prepare(std::string* error) {
  io_.reset();
  io_.read(0.0, &sample_);
  return port_.start(sample_, error);
}

void DeployedDriver::stream_reference(const control::ReferenceTrajectory* trajectory,
                                      const Eigen::Vector3d& anchor_P, double period_s) noexcept {
  stream_.configure(trajectory, anchor_P, period_s);
}

void DeployedDriver::start(const control::Oracle&) noexcept {
  samples_withheld_ = 0;
  commands_withheld_ = 0;
  stream_.restart();
}

control::Status DeployedDriver::control(double t_s, const control::Oracle&,
                                        const control::Reference& ref,
                                        const char** abort_cause) noexcept {
  // this period's sensors and the host's command: the reference speeds at t
  io_.read(t_s, &sample_);
  bool sample_ok = true;
  runtime::MotionCommand command{t_s, ref.eta.x(), ref.eta.y(), ++command_id_};
  const std::span<const runtime::ReferencePayload> frames =
      stream_.configured() ? stream_.frames(t_s) : std::span<const runtime::ReferencePayload>();
  bool command_sent = true;
  double thermal_gain_scale = 1.0;
  if (hook_ != nullptr) {
    PeriodIo io{t_s, &sample_, &sample_ok, &command, &command_sent, &thermal_gain_scale};
    hook_->apply(io);
  }
  if (command_sent) stream_.sent();  // the horizon went out
  samples_withheld_ += sample_ok ? 0 : 1;
  commands_withheld_ += command_sent ? 0 : 1;
  io_.set_thermal_gain_scale(thermal_gain_scale);

  // the runtime decides; its actuation is held until the next period
  runtime::Actuation actuation{};
  sample_ok_ = sample_ok;
  command_ = command;
  command_sent_ = command_sent;
  const control::Status status = port_.exchange(t_s, sample_, sample_ok, command, frames,
                                                command_sent, &actuation, abort_cause);
  io_.apply(actuation);
  if (log_ != nullptr) log_->observe(t_s, port_.faults(), command, command_sent);
  return status;
}

}  // namespace wheeltwin::deploy
