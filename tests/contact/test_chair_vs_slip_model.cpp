// Validation 3: the whole chair in MuJoCo with the LuGre tyre against the dissertation's
// 6-state slip ODE (controllers/models/slip_model.hpp) driven by the same torque history.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "chair_rig.hpp"
#include "wheeltwin/control/models/slip_model.hpp"
#include "wheeltwin/control/wheel_kinematics.hpp"

using wheeltwin::contact::testing::ChairRig;
using wheeltwin::contact::testing::RigOptions;
using wheeltwin::contact::testing::road_with;
namespace models = wheeltwin::control::models;

namespace {

// The 3-D effects the knife-edge ODE has no term for are neutralised in the rig: casters with
// normal-only contact and their swivels held (free, they swing around under the turn's
// inertial forces and move the centre of mass), no joint damping (the wheel bearings'
// 0.02 N m s/rad alone cost 2.4 N at 1.5 m/s), no bore moment, a laterally rigid patch
// (lateral sigma2 1000 s/m: the lumped patch otherwise creeps sideways whenever it slips) and,
// optionally, ground contacts twice as stiff as the model's (solref time constant 0.01 s): the
// soft contacts sink 0.25-0.40 mm under the turn's unequal loads, so each wheel's lever arm
// differs from the platform's single rolling radius by up to 0.05 %. Load transfer cannot be
// removed from the chair: the ODE runs twice, with the static loads (the dissertation's
// model) and with the chair's measured loads each step.
struct OdeRun {
  models::SlipModel model;
  models::SlipModel::State x = models::SlipModel::State::Zero();
  double pose[3] = {0.0, 0.0, 0.0};
  double sum_sq = 0.0, worst = 0.0;

  // one physics step in sub RK4 steps of the slip model and of the planar pose of P
  void advance(const Eigen::Vector2d& tau, const Eigen::Vector2d& theta, double dt, int sub) {
    const double h = dt / sub;
    for (int s = 0; s < sub; ++s) {
      auto f = [&](const models::SlipModel::State& y) { return model.xdot(y, tau, theta); };
      const auto k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
      const auto xn = x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      const double v0 = x[3], v1 = xn[3], w0 = x[2], w1 = xn[2];
      const double phi_mid = pose[2] + 0.25 * h * (w0 + w1);
      pose[0] += 0.5 * h * (v0 + v1) * std::cos(phi_mid);
      pose[1] += 0.5 * h * (v0 + v1) * std::sin(phi_mid);
      pose[2] += 0.5 * h * (w0 + w1);
      x = xn;
    }
  }
  void compare(double x_m, double y_m) {
    const double e = std::hypot(x_m - pose[0], y_m - pose[1]);
    sum_sq += e * e;
    worst = std::max(worst, e);
  }
};

struct Comparison {
  double rms_measured_m = 0.0, worst_measured_m = 0.0;  // ODE with the chair's loads
  double rms_static_m = 0.0, worst_static_m = 0.0;      // ODE with the static loads
};

// 10 s of T5.1's reference speeds tracked by a 200 Hz wheel-speed servo on the MuJoCo chair
// at theta 2; the ODEs get the same torques, held over each control period
Comparison compare_with_slip_ode(double contact_timeconst_s) {
  const double dt = 0.001, duration_s = 10.0;
  auto chair_road = road_with("lugre", 2.0);
  chair_road.tyre.bore_radius_m = 0.0;
  chair_road.tyre.lugre.sigma2_lat_s_per_m = 1000.0;
  ChairRig rig(chair_road, dt,
               RigOptions{.frictionless_casters = true,
                          .undamped_joints = true,
                          .locked_swivels = true,
                          .contact_timeconst_s = contact_timeconst_s});
  EXPECT_TRUE(rig.run->reset(0.0, 0.0, 0.0).ok);
  const auto& P = rig.plant.platform;
  const auto wheels = rig.run->contact().wheels(rig.run->model(), rig.run->data());

  // the ODE: the chair's platform, the same longitudinal tyre, the settled drive-wheel loads
  const Eigen::Vector2d static_loads(wheels.normal_load_N[0], wheels.normal_load_N[1]);
  const models::SlipModel ode(P, chair_road.tyre.lugre.longitudinal, static_loads);
  OdeRun fixed{ode}, measured{ode};
  const Eigen::Vector2d theta(2.0, 2.0);

  const Eigen::Vector2d target = wheeltwin::control::wheel_speeds_radps(P, {1.5, 1.0});
  const long n = std::lround(duration_s / dt), every = std::lround(0.005 / dt);
  Eigen::Vector2d tau = Eigen::Vector2d::Zero();
  for (long k = 0; k < n; ++k) {
    if (k % every == 0) {
      for (int i = 0; i < 2; ++i)
        tau[i] = std::clamp(20.0 * (target[i] - rig.wheel_rate_radps(i)), -60.0, 60.0);
    }
    if (!rig.run->step(tau[0], tau[1]).ok) {
      ADD_FAILURE() << "the chair's step failed at " << k * dt << " s";
      break;
    }
    const auto w = rig.run->contact().wheels(rig.run->model(), rig.run->data());
    measured.model.set_normal_load_N(Eigen::Vector2d(w.normal_load_N[0], w.normal_load_N[1]));
    fixed.advance(tau, theta, dt, 10);
    measured.advance(tau, theta, dt, 10);
    const auto c = rig.state();
    fixed.compare(c.x_m, c.y_m);
    measured.compare(c.x_m, c.y_m);
  }
  return {std::sqrt(measured.sum_sq / n), measured.worst, std::sqrt(fixed.sum_sq / n), fixed.worst};
}

void print(const char* label, const Comparison& c) {
  std::printf(
      "chair vs 6-state slip ODE, 10 s of T5.1 speeds at theta 2, %s: pose RMS %.1f mm (worst "
      "%.1f mm) with the measured loads, %.1f mm (worst %.1f mm) with static loads: load "
      "transfer adds %.1f mm\n",
      label, 1e3 * c.rms_measured_m, 1e3 * c.worst_measured_m, 1e3 * c.rms_static_m,
      1e3 * c.worst_static_m, 1e3 * (c.rms_static_m - c.rms_measured_m));
}

}  // namespace

// Measured: 1.2 mm RMS (worst 1.4 mm) with the stiffer contacts, 6.1 mm (worst 9.7 mm) with
// the model's; load transfer (the ODE on static loads) adds about 120 mm in both.
TEST(ChairVsSlipModel, NeutralisedChairFollowsTheSixStateSlipOdeWithinOneCentimetre) {
  const Comparison stiff = compare_with_slip_ode(0.01);
  print("contacts twice as stiff", stiff);
  EXPECT_LT(stiff.rms_measured_m, 0.01);
  EXPECT_LT(stiff.worst_measured_m, 0.01);
  EXPECT_GT(stiff.rms_static_m, 0.05);  // load transfer matters: the 3-D chair's own effect

  const Comparison own = compare_with_slip_ode(0.0);
  print("the model's contacts", own);
  EXPECT_LT(own.rms_measured_m, 0.01);
}
