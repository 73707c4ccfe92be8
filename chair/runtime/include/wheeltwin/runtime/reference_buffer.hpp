// The runtime's horizon buffer of a reference trajectory (trajectory mode): the samples the
// host streamed ahead of time, kept in time order, read at the runtime's clock through the
// host's trajectory clock. A lost datagram leaves a gap that the samples around it bridge;
// only when the newest sample is behind the clock does the buffer run dry.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "wheeltwin/control/types.hpp"
#include "wheeltwin/runtime/payloads.hpp"

namespace wheeltwin::runtime {

/// What a look-up found.
enum class ReferenceLookup {
  kOk,    ///< A sample at or around the time (interpolated), or the first one before it.
  kHold,  ///< Past the trajectory's final sample: its pose, at rest.
  kDry,   ///< Past the newest sample of a trajectory that has not ended: nothing to follow.
};

/// Samples of one trajectory at a time. accept() and at() never allocate and never throw.
class ReferenceBuffer {
 public:
  /// Samples kept (the oldest are dropped first): 1.28 s at 200 Hz.
  static constexpr std::size_t kCapacity = 256;

  /// Takes a frame that arrived at runtime time arrival_t_s [s]. A new trajectory id empties
  /// the buffer and starts that trajectory; samples not newer than the newest kept are
  /// skipped (each sample is sent twice). False, and nothing kept, for id 0 or a non-finite
  /// value.
  bool accept(const ReferencePayload& p, double arrival_t_s) noexcept;

  /// The reference at runtime time t_s [s], in the reference frame: the trajectory time is
  /// t_s minus the smallest (arrival - host_t_s) seen, so the host's clock is followed with
  /// the fastest transit of its frames. Poses and speeds are interpolated linearly between
  /// the two samples around the time (the heading along the shorter arc).
  ReferenceLookup at(double t_s, control::Reference* out) const noexcept;

  /// Forgets the trajectory (an empty buffer reads kDry).
  void clear() noexcept;

  std::uint32_t trajectory_id() const noexcept { return id_; }
  /// The chair's pose of P in the reference frame at the trajectory's start, as sent.
  const std::array<double, 3>& anchor() const noexcept { return anchor_; }
  std::size_t size() const noexcept { return size_; }
  /// Runtime time the last frame of the trajectory was accepted [s].
  double last_arrival_s() const noexcept { return last_arrival_s_; }
  /// True when the newest sample is the trajectory's final one.
  bool ended() const noexcept { return ended_; }
  /// Time the newest sample leads runtime time t_s by [s] (negative: dry; 0 when empty).
  double lead_s(double t_s) const noexcept;
  /// Frames refused (id 0, non-finite values) since construction.
  std::uint64_t rejected() const noexcept { return rejected_; }

 private:
  const ReferenceSample& sample(std::size_t i) const noexcept {
    return ring_[(head_ + i) % kCapacity];
  }

  std::array<ReferenceSample, kCapacity> ring_{};
  std::size_t head_ = 0;  // index of the oldest sample
  std::size_t size_ = 0;
  std::uint32_t id_ = 0;
  std::array<double, 3> anchor_{};
  double offset_s_ = 0.0;  // runtime time minus trajectory time
  double last_arrival_s_ = 0.0;
  bool ended_ = false;  // the newest sample is the final one
  std::uint64_t rejected_ = 0;
};

}  // namespace wheeltwin::runtime
