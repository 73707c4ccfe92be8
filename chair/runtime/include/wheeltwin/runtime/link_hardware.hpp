// Hardware over the link: a sub-controller process (the chair's, or the twin in HIL mode)
// sends SensorPayload frames and receives ActuationPayload frames. The over-temperature
// reset is never taken from the link: it is a local input of this process.
#pragma once

#include <atomic>
#include <memory>

#include "wheeltwin/runtime/hardware.hpp"
#include "wheeltwin/runtime/link_endpoint.hpp"

namespace wheeltwin::runtime {

/// The link backend. read() drains at most max_datagrams_per_read datagrams per call, so that
/// a flood cannot stretch a period.
class LinkHardware final : public Hardware {
 public:
  /// endpoint: opened towards the sub-controller; max_sample_age_s: a sample older than this
  /// is not fresh [s].
  LinkHardware(std::unique_ptr<LinkEndpoint> endpoint, double max_sample_age_s,
               int max_datagrams_per_read = 512) noexcept;

  bool read(double t_s, SensorSample* out) noexcept override;
  void write(const Actuation& out) noexcept override;
  const char* name() const noexcept override { return "link"; }

  /// Presses the local reset for the next read (thread-safe; e.g. from a local console).
  void press_local_reset() noexcept { reset_pressed_.store(true); }
  const LinkEndpoint& endpoint() const noexcept { return *endpoint_; }

 private:
  std::unique_ptr<LinkEndpoint> endpoint_;
  double max_sample_age_s_;
  int max_datagrams_;
  SensorPayload last_{};
  double last_rx_t_s_ = -1e9;
  std::atomic<bool> reset_pressed_{false};
};

/// Fills a SensorSample from a payload received at t_s (local reset false).
void to_sample(const SensorPayload& p, double t_s, SensorSample* out) noexcept;
/// Fills a payload from a sample (for the process that plays the sub-controller).
SensorPayload to_payload(const SensorSample& s) noexcept;

}  // namespace wheeltwin::runtime
