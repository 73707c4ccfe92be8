#include "wheeltwin/host/reference_stream.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::host {

void ReferenceStream::configure(const control::ReferenceTrajectory* trajectory,
                                const Eigen::Vector3d& anchor_P, double period_s,
                                double end_s) noexcept {
  trajectory_ = trajectory;
  anchor_P_ = anchor_P;
  period_s_ = period_s;
  end_s_ = end_s;
}

void ReferenceStream::restart() noexcept {
  burst_ = true;
  final_sent_ = false;
  ++trajectory_id_;
}

std::span<const runtime::ReferencePayload> ReferenceStream::frames(double t_s) noexcept {
  if (trajectory_ == nullptr) return {};
  // samples at t_s + k period_s: k = 0 .. lead on the first period (the whole horizon), else
  // the newest two (each sample goes out in two consecutive frames); none after end_s, whose
  // sample carries the final flag
  const long lead = std::lround(kLead_s / period_s_);
  const long first = burst_ ? 0 : lead;
  const long last = lead + 1;
  const double end_tol_s = 1e-9 * std::max(1.0, std::abs(end_s_));
  std::size_t n = 0;
  bool ended = false;
  for (long k = first; k <= last && n < kMaxFrames && !ended; k += 2) {
    runtime::ReferencePayload p{};
    p.trajectory_id = trajectory_id_;
    p.host_t_s = t_s;
    p.anchor = {anchor_P_.x(), anchor_P_.y(), anchor_P_.z()};
    const auto want = static_cast<std::size_t>(std::min<long>(2, last - k + 1));
    for (std::size_t i = 0; i < want && !ended; ++i) {
      double t = t_s + static_cast<double>(k + static_cast<long>(i)) * period_s_;
      if (t >= end_s_ - end_tol_s) {
        t = end_s_;
        ended = true;
        p.flags = runtime::ReferencePayload::kFlagFinal;
      }
      const control::Reference r = trajectory_->at(t);
      p.samples[p.count++] = {t,         r.pose.x(), r.pose.y(),    r.pose.z(),
                              r.eta.x(), r.eta.y(),  r.eta_dot.x(), r.eta_dot.y()};
    }
    frames_[n++] = p;
  }
  if (ended) final_sent_ = true;
  return {frames_.data(), n};
}

}  // namespace wheeltwin::host
