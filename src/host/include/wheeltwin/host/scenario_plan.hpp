// What wheeltwin-host streams for a scenario: the scenario's reference as the twin's deployed
// runs build it (the planner's open yaw caps set to the runtime's safety limits), where the
// chair stands when it starts, and how long it lasts. MuJoCo-free: the scenario layer parses.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/host/host_link.hpp"
#include "wheeltwin/host/reference_stream.hpp"
#include "wheeltwin/runtime/safety_supervisor.hpp"
#include "wheeltwin/scenario/reference_spec.hpp"
#include "wheeltwin/scenario/scenario.hpp"

namespace wheeltwin::host {

/// spec with the planner's yaw caps it leaves open (limits.w_max_radps,
/// limits.w_dot_max_radps2 infinite) set to safety.yaw_rate_limit_radps and
/// safety.yaw_accel_limit_radps2, so that plans stay within what the runtime follows.
scenario::ReferenceSpec runtime_capped(const scenario::ReferenceSpec& spec,
                                       const runtime::SafetyLimits& safety);

/// A scenario's reference, ready to stream.
struct ScenarioPlan {
  std::unique_ptr<control::ReferenceTrajectory> trajectory;
  Eigen::Vector3d anchor_P = Eigen::Vector3d::Zero();  ///< The scenario's initial pose of P.
  double duration_s = 0.0;                             ///< The scenario's duration [s].
  std::string name;                                    ///< The scenario's name.
};

/// The plan of s against the runtime's safety limits. Throws std::runtime_error naming the
/// scenario file when the reference cannot be built.
ScenarioPlan plan_scenario(const scenario::Scenario& s, const runtime::SafetyLimits& safety);

/// A DriveSource streaming a plan's reference in trajectory mode: drive time is trajectory
/// time; done once the final sample (at the scenario's duration) has gone out.
class ScenarioSource final : public DriveSource {
 public:
  /// plan must outlive the source; period_s [s] is the runtime's period.
  ScenarioSource(const ScenarioPlan& plan, double period_s) noexcept;
  HostMessage message(double t_s) noexcept override;
  void sent() noexcept override { stream_.sent(); }
  bool ending() const noexcept override { return stream_.final_sent(); }
  bool done(double t_s) const noexcept override {
    return t_s >= stream_.end_s() && stream_.final_sent();
  }

 private:
  ReferenceStream stream_;
};

}  // namespace wheeltwin::host
