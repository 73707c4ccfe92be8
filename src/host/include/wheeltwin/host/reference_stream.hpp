// The host's side of trajectory mode (docs/link-protocol.md section 4, Reference): the
// frames that keep the runtime's horizon buffer a lead ahead of the host's clock, each sample
// travelling in two consecutive frames. The twin's deployed loop (SIL, HIL) and
// wheeltwin-host stream a reference through this one class.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/runtime/payloads.hpp"

namespace wheeltwin::host {

/// Builds the Reference frames of each period. Never allocates, never throws.
class ReferenceStream {
 public:
  /// How far ahead of its time the host streams samples [s]: frames lost for up to this
  /// long cost nothing.
  static constexpr double kLead_s = 0.25;
  /// Frames of the first period's burst at most (two samples each).
  static constexpr std::size_t kMaxFrames = 64;

  /// Streams trajectory (not null; it must outlive the stream) sampled every period_s [s],
  /// anchored at anchor_P (x [m], y [m], th [rad] of P where the chair stands when the
  /// trajectory starts). end_s [s]: the trajectory's last instant; its sample goes out with
  /// the final flag and no sample after it (infinite: never ends). Set-up only.
  void configure(const control::ReferenceTrajectory* trajectory, const Eigen::Vector3d& anchor_P,
                 double period_s, double end_s = std::numeric_limits<double>::infinity()) noexcept;

  /// A new trajectory from the next frames() on: a new id, and the whole horizon first.
  void restart() noexcept;

  /// The frames for the period at trajectory time t_s [s]: the horizon [t_s, t_s + lead]
  /// until sent() was called after a restart(), then the two newest samples.
  std::span<const runtime::ReferencePayload> frames(double t_s) noexcept;

  /// The frames of the last frames() call went out (the horizon burst is done).
  void sent() noexcept { burst_ = false; }

  bool configured() const noexcept { return trajectory_ != nullptr; }
  std::uint32_t trajectory_id() const noexcept { return trajectory_id_; }
  double end_s() const noexcept { return end_s_; }
  /// The final sample has gone out in a frame.
  bool final_sent() const noexcept { return final_sent_; }

 private:
  const control::ReferenceTrajectory* trajectory_ = nullptr;
  Eigen::Vector3d anchor_P_ = Eigen::Vector3d::Zero();
  double period_s_ = 0.005;
  double end_s_ = std::numeric_limits<double>::infinity();
  bool burst_ = true;
  bool final_sent_ = false;
  std::uint32_t trajectory_id_ = 0;
  std::array<runtime::ReferencePayload, kMaxFrames> frames_{};
};

}  // namespace wheeltwin::host
