#include "wheeltwin/host/scenario_plan.hpp"

#include <cmath>
#include <stdexcept>

#include "wheeltwin/scenario/reference_builder.hpp"

namespace wheeltwin::host {

scenario::ReferenceSpec runtime_capped(const scenario::ReferenceSpec& spec,
                                       const runtime::SafetyLimits& safety) {
  scenario::ReferenceSpec r = spec;
  // the planned types carry speed limits; the others have no yaw caps to fill
  std::visit(
      [&safety](auto& k) {
        if constexpr (requires { k.limits; }) {
          if (std::isinf(k.limits.w_max_radps)) k.limits.w_max_radps = safety.yaw_rate_limit_radps;
          if (std::isinf(k.limits.w_dot_max_radps2))
            k.limits.w_dot_max_radps2 = safety.yaw_accel_limit_radps2;
        }
      },
      r.kind);
  return r;
}

ScenarioPlan plan_scenario(const scenario::Scenario& s, const runtime::SafetyLimits& safety) {
  auto built = scenario::build_reference(runtime_capped(s.reference, safety), s.initial_pose);
  if (!built.ok())
    throw std::runtime_error(s.file.string() + ": reference: " + built.error().message());
  ScenarioPlan p;
  p.trajectory = std::move(built).value();
  p.anchor_P = {s.initial_pose.x_m, s.initial_pose.y_m, s.initial_pose.heading_rad};
  p.duration_s = s.duration_s;
  p.name = s.name;
  return p;
}

ScenarioSource::ScenarioSource(const ScenarioPlan& plan, double period_s) noexcept {
  stream_.configure(plan.trajectory.get(), plan.anchor_P, period_s, plan.duration_s);
  stream_.restart();
}

HostMessage ScenarioSource::message(double t_s) noexcept {
  HostMessage m;
  m.frames = stream_.frames(t_s);
  return m;
}

}  // namespace wheeltwin::host
