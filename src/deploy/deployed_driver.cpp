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
  trajectory_ = trajectory;
  anchor_P_ = anchor_P;
  period_s_ = period_s;
}

void DeployedDriver::start(const control::Oracle&) noexcept {
  samples_withheld_ = 0;
  commands_withheld_ = 0;
  burst_ = true;
  ++trajectory_id_;
}

void DeployedDriver::build_frames(double t_s) noexcept {
  // samples at t_s + k period_s: k = 0 .. lead on the first period (the whole horizon), else
  // the newest two (each sample goes out in two consecutive frames)
  const long lead = std::lround(kLead_s / period_s_);
  const long first = burst_ ? 0 : lead;
  const long last = lead + 1;
  frame_count_ = 0;
  for (long k = first; k <= last && frame_count_ < kMaxFrames; k += 2) {
    runtime::ReferencePayload& p = frames_[frame_count_++];
    p = runtime::ReferencePayload{};
    p.trajectory_id = trajectory_id_;
    p.host_t_s = t_s;
    p.anchor = {anchor_P_.x(), anchor_P_.y(), anchor_P_.z()};
    p.count = static_cast<std::uint8_t>(std::min<long>(2, last - k + 1));
    for (std::size_t i = 0; i < p.count; ++i) {
      const double t = t_s + static_cast<double>(k + static_cast<long>(i)) * period_s_;
      const control::Reference r = trajectory_->at(t);
      p.samples[i] = {t,         r.pose.x(), r.pose.y(),    r.pose.z(),
                      r.eta.x(), r.eta.y(),  r.eta_dot.x(), r.eta_dot.y()};
    }
  }
}

control::Status DeployedDriver::control(double t_s, const control::Oracle&,
                                        const control::Reference& ref,
                                        const char** abort_cause) noexcept {
  // this period's sensors and the host's command: the reference speeds at t
  io_.read(t_s, &sample_);
  bool sample_ok = true;
  runtime::MotionCommand command{t_s, ref.eta.x(), ref.eta.y(), ++command_id_};
  frame_count_ = 0;
  if (trajectory_ != nullptr) build_frames(t_s);
  bool command_sent = true;
  double thermal_gain_scale = 1.0;
  if (hook_ != nullptr) {
    PeriodIo io{t_s, &sample_, &sample_ok, &command, &command_sent, &thermal_gain_scale};
    hook_->apply(io);
  }
  if (command_sent) burst_ = false;  // the horizon went out
  samples_withheld_ += sample_ok ? 0 : 1;
  commands_withheld_ += command_sent ? 0 : 1;
  io_.set_thermal_gain_scale(thermal_gain_scale);

  // the runtime decides; its actuation is held until the next period
  runtime::Actuation actuation{};
  sample_ok_ = sample_ok;
  command_ = command;
  command_sent_ = command_sent;
  const control::Status status =
      port_.exchange(t_s, sample_, sample_ok, command,
                     std::span<const runtime::ReferencePayload>(frames_.data(), frame_count_),
                     command_sent, &actuation, abort_cause);
  io_.apply(actuation);
  if (log_ != nullptr) log_->observe(t_s, port_.faults(), command, command_sent);
  return status;
}

}  // namespace wheeltwin::deploy
