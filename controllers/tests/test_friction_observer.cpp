// LuGre bristle observer on the slip plant: from a wrong initial guess the estimate z_hat
// converges to the plant's z, faster than the open-loop bristle model, on dry and slippery
// roads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "wheeltwin/control/friction_observer.hpp"
#include "wheeltwin/control/models/example_platform.hpp"
#include "wheeltwin/control/models/plant_simulator.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
using wheeltwin::testing::absolute;

namespace {

constexpr double kDt = 0.005;

struct Convergence {
  double err_at_1s = 0.0;  // max |z - z_hat| over both wheels at 1 s after start [m]
  double err_late = 0.0;   // max |z - z_hat| over 3..8 s [m]
  double z_scale = 0.0;    // max |z| over the run [m]
};

// open-loop torques (times torque_scale) that drive, brake and turn; the observer starts at z_hat =
// 0 after 2 s
Convergence run(double theta, double bandwidth_radps, double torque_scale) {
  const wc::PlatformParams p = wc::models::example_platform();
  wc::models::PlantOptions opt;
  opt.kind = wc::models::PlantKind::kSlip;
  opt.theta = Eigen::Vector2d::Constant(theta);
  wc::models::PlantSimulator plant(p, opt);
  plant.reset(Eigen::Vector3d::Zero(), Eigen::Vector2d(0.5, 0.0));
  auto torque = [torque_scale](double t) -> Eigen::Vector2d {
    return torque_scale * Eigen::Vector2d(12.0 * std::sin(0.9 * t) + 4.0 * std::sin(3.1 * t),
                                          12.0 * std::sin(0.9 * t + 0.6) + 4.0 * std::cos(2.3 * t));
  };
  wc::FrictionObserverConfig cfg;
  cfg.platform = p;
  cfg.tyre = opt.tyre;
  cfg.bandwidth_radps = bandwidth_radps;
  wc::FrictionObserver obs;
  EXPECT_EQ(obs.configure(cfg), wc::Status::kOk);

  Convergence c;
  Eigen::Vector2d tau = torque(0.0);
  bool started = false;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * kDt;
    const wc::Oracle o = plant.oracle();
    const wc::Measurements m = plant.measurements();
    c.z_scale = std::max(c.z_scale, o.bristle_m.cwiseAbs().maxCoeff());
    if (t >= 2.0) {
      if (!started) {
        obs.reset(m.wheel_speed_radps);
        started = true;
      } else {
        obs.update(tau, m.wheel_speed_radps, o.eta, o.normal_load_N, o.theta, kDt);
      }
      const double err = (o.bristle_m - obs.bristle_m()).cwiseAbs().maxCoeff();
      if (std::abs(t - 3.0) < 0.5 * kDt) c.err_at_1s = err;
      if (t >= 5.0) c.err_late = std::max(c.err_late, err);
    }
    tau = torque(t);
    plant.advance(tau, kDt);
  }
  return c;
}

}  // namespace

TEST(FrictionObserver, BristleEstimateConvergesOnADryRoad) {
  const Convergence obs = run(1.0, 20.0, 1.0);
  const Convergence open = run(1.0, 0.0, 1.0);
  std::printf(
      "theta 1: |z| max %.2e m; observer err %.2e (1 s) %.2e (late); open loop %.2e "
      "(1 s) %.2e (late)\n",
      obs.z_scale, obs.err_at_1s, obs.err_late, open.err_at_1s, open.err_late);
  EXPECT_LT(obs.err_at_1s, 0.05 * obs.z_scale);
  EXPECT_LT(obs.err_late, 0.02 * obs.z_scale);
  EXPECT_LT(obs.err_at_1s, 0.5 * open.err_at_1s);
}

TEST(FrictionObserver, BristleEstimateConvergesOnASlipperyRoad) {
  // twice the torque: about 190 N of demand against 130 N of traction, so the tyres slide
  const Convergence obs = run(2.0, 20.0, 2.0);
  std::printf("theta 2: |z| max %.2e m; observer err %.2e (1 s) %.2e (late)\n", obs.z_scale,
              obs.err_at_1s, obs.err_late);
  EXPECT_LT(obs.err_at_1s, 0.05 * obs.z_scale);
  EXPECT_LT(obs.err_late, 0.02 * obs.z_scale);
}

TEST(FrictionObserver, RejectsBadConfiguration) {
  wc::FrictionObserverConfig cfg;  // zero platform
  wc::FrictionObserver obs;
  EXPECT_EQ(obs.configure(cfg), wc::Status::kInvalidParameter);
  cfg.platform = wc::models::example_platform();
  cfg.damping = 0.0;
  EXPECT_EQ(obs.configure(cfg), wc::Status::kInvalidParameter);
}
