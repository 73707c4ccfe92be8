// The MJCF chair against the dissertation's no-slip model (the dissertation, ch. 3.2), both driven
// by the same torque history: pins the dynamics and the derived parameter table together.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "wheeltwin/contact/native_friction.hpp"
#include "wheeltwin/control/models/no_slip_model.hpp"
#include "wheeltwin/model/chair_model.hpp"
#include "wheeltwin/model/chassis_state.hpp"
#include "wheeltwin/sim/simulation.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace {

using wheeltwin::testing::Tolerance;
namespace sim = wheeltwin::sim;
namespace model = wheeltwin::model;
namespace models = wheeltwin::control::models;

const char* kModel = WHEELTWIN_SOURCE_DIR "/models/wheelchair.xml";

// a torque history that drives, turns both ways and brakes, below the tip-over limit
Eigen::Vector2d torque_at(double t) {
  const double base = 10.0 * std::sin(0.9 * t) + 2.0;
  const double turn = 5.0 * std::sin(1.7 * t);
  return {base + turn, base - turn};
}

TEST(NoSlipAgreement, MjcfChairFollowsTheNoSlipModelUnderATorqueHistory) {
  const model::ChairModel chair = model::load_chair_model(kModel);
  sim::Simulation s(chair, std::make_unique<wheeltwin::contact::NativeFriction>(chair), {});
  ASSERT_TRUE(s.reset(0.0, 0.0, 0.0).ok);
  const models::NoSlipModel plant(chair.platform);

  // the no-slip ODE, RK4 at the same step with the torque held over each step; the model's
  // wheel-bearing damping b acts on each wheel's spin rate (v +- R w) / r
  const double dt = chair.model->opt.timestep;
  const double b = chair.model->dof_damping[chair.ids.wheel_dof[0]];
  const double R = chair.platform.R_m, r = chair.platform.r_m;
  Eigen::Vector2d eta = Eigen::Vector2d::Zero();
  double max_dv = 0.0, max_dw = 0.0, max_v = 0.0, max_w = 0.0;
  const int n = static_cast<int>(std::lround(5.0 / dt));
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d tau = torque_at(k * dt);
    const auto f = [&](const Eigen::Vector2d& e) {
      const Eigen::Vector2d spin((e.x() + R * e.y()) / r, (e.x() - R * e.y()) / r);
      return plant.eta_dot(e, tau - b * spin);
    };
    const Eigen::Vector2d k1 = f(eta), k2 = f(eta + 0.5 * dt * k1), k3 = f(eta + 0.5 * dt * k2),
                          k4 = f(eta + dt * k3);
    eta += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    ASSERT_TRUE(s.step(tau.x(), tau.y()).ok);
    const model::ChassisState c = model::chassis_state(s.model(), s.data(), chair.ids);
    max_dv = std::max(max_dv, std::abs(c.v_mps - eta.x()));
    max_dw = std::max(max_dw, std::abs(c.w_radps - eta.y()));
    max_v = std::max(max_v, std::abs(eta.x()));
    max_w = std::max(max_w, std::abs(eta.y()));
  }
  std::printf(
      "no-slip agreement over 5 s: max |dv| %.4f m/s (peak v %.3f), max |dw| %.4f rad/s "
      "(peak w %.3f)\n",
      max_dv, max_v, max_dw, max_w);
  // tolerance: 3% of the peak speeds; the MJCF chair has caster wheels and swivels (rolling
  // and swivel inertia, scrub) and soft contacts that the 2-DOF model leaves out
  EXPECT_WITHIN(max_dv, 0.0, Tolerance{0.03 * max_v, 0.0});
  EXPECT_WITHIN(max_dw, 0.0, Tolerance{0.03 * max_w, 0.0});
}

}  // namespace
