// Validation 4, 5 and 6 on the whole chair: parked on a slope, a passive coast, and timestep
// convergence, with the LuGre tyre inside MuJoCo's step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "chair_rig.hpp"
#include "wheeltwin/control/wheel_kinematics.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"
#include "wheeltwin/testing/tolerance.hpp"

using wheeltwin::contact::testing::ChairRig;
using wheeltwin::contact::testing::road_with;
using wheeltwin::testing::absolute;

namespace {

constexpr double kDeg = M_PI / 180.0;

// creep of the chair parked on a 6 deg slope with its wheels held by a stiff servo [m]
double parked_creep_m(const std::string& contact, double heading_rad) {
  auto road = road_with(contact);
  road.slope_rad = 6.0 * kDeg;
  road.slope_heading_rad = 0.0;  // uphill along +x
  ChairRig rig(road, 0.001);
  EXPECT_TRUE(rig.run->reset(0.0, 0.0, heading_rad).ok);
  const double q0[2] = {rig.wheel_angle_rad(0), rig.wheel_angle_rad(1)};
  auto hold = [&](int i) {
    const double tau = -2000.0 * (rig.wheel_angle_rad(i) - q0[i]) - 100.0 * rig.wheel_rate_radps(i);
    return std::clamp(tau, -60.0, 60.0);
  };
  double x0 = 0.0, y0 = 0.0;
  const int settle = 5000, hold_steps = 30000;
  for (int k = 0; k < settle + hold_steps; ++k) {
    if (k == settle) {
      x0 = rig.state().x_m;
      y0 = rig.state().y_m;
    }
    EXPECT_TRUE(rig.run->step(hold(0), hold(1)).ok);
  }
  return std::hypot(rig.state().x_m - x0, rig.state().y_m - y0);
}

}  // namespace

TEST(ChairContact, ParkedOnSixDegreeSlopeWithWheelsHeldCreepsLessThanOneMillimetre) {
  for (double heading : {0.0, 90.0 * kDeg}) {
    const double lugre = parked_creep_m("lugre", heading);
    const double native = parked_creep_m("mujoco", heading);
    std::printf(
        "6 deg slope, heading %.0f deg: creep in 30 s LuGre %.4f mm, MuJoCo native "
        "%.4f mm\n",
        heading / kDeg, 1e3 * lugre, 1e3 * native);
    EXPECT_LT(lugre, 1e-3) << "heading " << heading;
  }
}

TEST(ChairContact, CoastingChairWithZeroTorqueNeverGainsMechanicalEnergy) {
  ChairRig rig(road_with("lugre"), 0.001, {.energy = true});
  ASSERT_TRUE(rig.run->reset(0.0, 0.0, 0.0).ok);
  // launch: forward speed and yaw rate with matching drive-wheel spin
  mjData* d = rig.run->data();
  const auto& ids = rig.plant.ids;
  const double v = 1.0, w = 0.6;
  const Eigen::Vector2d spin_radps =
      wheeltwin::control::wheel_speeds_radps(rig.plant.platform, {v, w});
  d->qvel[ids.root_qvel + 0] = v;
  d->qvel[ids.root_qvel + 5] = w;
  d->qvel[ids.wheel_dof[0]] = spin_radps.x();
  d->qvel[ids.wheel_dof[1]] = spin_radps.y();
  auto energy = [&] { return d->energy[0] + d->energy[1]; };
  ASSERT_TRUE(rig.run->step(0.0, 0.0).ok);
  const double e0 = energy();
  double prev = e0, worst_rise = 0.0;
  for (int k = 0; k < 4000; ++k) {
    ASSERT_TRUE(rig.run->step(0.0, 0.0).ok);
    if (k % 10 == 9) {
      worst_rise = std::max(worst_rise, energy() - prev);
      prev = energy();
    }
  }
  std::printf("coast: energy %.3f J -> %.3f J in 4 s, largest rise over 10 ms %.2e J\n", e0,
              energy(), worst_rise);
  EXPECT_LT(energy(), e0);
  // contact penetration is not in MuJoCo's potential energy: allow its sub-millijoule wobble
  EXPECT_LE(worst_rise, 1e-3);
}

namespace {

// T5.1's reference (v_r = 1.5 m/s, w_r = 1 rad/s) tracked by a 200 Hz wheel-speed servo on
// theta = 2; returns the final pose [x, y, heading]
std::array<double, 3> t51_final_pose(double timestep_s) {
  ChairRig rig(road_with("lugre", 2.0), timestep_s);
  EXPECT_TRUE(rig.run->reset(0.0, 0.0, 0.0).ok);
  const double R = rig.plant.platform.R_m, r = rig.plant.platform.r_m;
  const double target[2] = {(1.5 + R * 1.0) / r, (1.5 - R * 1.0) / r};
  const long n = std::lround(10.0 / timestep_s), every = std::lround(0.005 / timestep_s);
  double tau[2] = {0.0, 0.0};
  for (long k = 0; k < n; ++k) {
    if (k % every == 0) {
      for (int i = 0; i < 2; ++i)
        tau[i] = std::clamp(20.0 * (target[i] - rig.wheel_rate_radps(i)), -60.0, 60.0);
    }
    EXPECT_TRUE(rig.run->step(tau[0], tau[1]).ok);
  }
  const auto s = rig.state();
  return {s.x_m, s.y_m, s.heading_rad};
}

}  // namespace

TEST(ChairContact, HalvingTheTimestepMovesTheFinalPoseOfT51LessThanOneMillimetre) {
  const auto a = t51_final_pose(0.001), b = t51_final_pose(0.0005);
  const double dp = std::hypot(a[0] - b[0], a[1] - b[1]);
  std::printf(
      "T5.1 servo run, 10 s: final pose (%.4f, %.4f, %.4f) at 1 ms, (%.4f, %.4f, %.4f) "
      "at 0.5 ms, position difference %.3f mm\n",
      a[0], a[1], a[2], b[0], b[1], b[2], 1e3 * dp);
  EXPECT_LT(dp, 1e-3);
}

TEST(ChairContact, StiffTyreStaysStableAtHalfOneAndTwoMillisecondsThroughReversalAndStandstill) {
  double v_end_fine[2] = {0.0, 0.0};
  for (double dt : {0.0005, 0.001, 0.002}) {
    for (int j = 0; j < 2; ++j) {
      const double theta = j == 0 ? 1.0 : 5.0;
      auto road = road_with("lugre", theta);
      auto& p = road.tyre.lugre;
      p.longitudinal.sigma0_per_m = p.sigma0_lat_per_m = 3000.0;
      p.longitudinal.sigma1_s_per_m = p.sigma1_lat_s_per_m = 50.0;
      // the tyre alone: on ice 60 N m tips the chair onto its anti-tip rollers, whose impacts
      // would otherwise decide the coast
      ChairRig rig(road, dt, {.anti_tip_rollers = false});
      ASSERT_TRUE(rig.run->reset(0.0, 0.0, 0.0).ok);
      // full torque, full reverse torque (slip reversal), a hard turn, then standstill
      const long n = std::lround(1.0 / dt);
      double v_max = 0.0;
      for (int phase = 0; phase < 4; ++phase) {
        const double tr = phase == 0 ? 60.0 : phase == 1 ? -60.0 : phase == 2 ? 60.0 : 0.0;
        const double tl = phase == 2 ? -60.0 : tr;
        for (long k = 0; k < n; ++k) {
          const auto c = rig.run->step(tr, tl);
          ASSERT_TRUE(c.ok) << "dt " << dt << " theta " << theta << ": " << c.cause;
        }
        v_max = std::max(v_max, std::abs(rig.state().v_mps));
      }
      EXPECT_LT(v_max, 5.0) << "dt " << dt << " theta " << theta;
      // the coast after the manoeuvre ends at the same speed whatever the step
      const double v_end = rig.state().v_mps;
      std::printf("sigma0 3000, sigma1 50, dt %.1f ms, theta %.0f: final speed %.4f m/s\n",
                  1e3 * dt, theta, v_end);
      if (dt == 0.0005) v_end_fine[j] = v_end;
      EXPECT_WITHIN(v_end, v_end_fine[j], wheeltwin::testing::relative(0.02))
          << "dt " << dt << " theta " << theta;
    }
  }
}

TEST(ChairContact, LugreStepAllocatesNothingAfterSetUp) {
  auto road = road_with("lugre", 2.0);
  road.patches.push_back({"wet", {{0.5, -2.0}, {5.0, -2.0}, {5.0, 2.0}, {0.5, 2.0}}, 3.0, 0.2});
  ChairRig rig(road, 0.001);
  ASSERT_TRUE(rig.run->reset(0.0, 0.0, 0.0).ok);
  ASSERT_TRUE(rig.run->step(30.0, 20.0).ok);
  const wheeltwin::testing::AllocationCounter counter;
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(rig.run->step(30.0, 20.0).ok);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(ChairContact, ClimbsARampOntoItsTopAndHoldsThere) {
  auto road = road_with("lugre");
  wheeltwin::scenario::RampSpec ramp;
  ramp.x_m = 1.0;
  ramp.angle_rad = 6.0 * kDeg;
  ramp.length_m = 2.5;
  ramp.top_length_m = 2.0;
  road.ramps.push_back(ramp);
  ChairRig rig(road, 0.001);
  ASSERT_TRUE(rig.run->reset(0.0, 0.0, 0.0).ok);
  const double r = rig.plant.platform.r_m;
  double tau[2] = {0.0, 0.0};
  for (int k = 0; k < 12000; ++k) {
    // 0.5 m/s wheel-speed servo, then stop on the top
    const double v_target = rig.state().x_m < 4.3 ? 0.5 : 0.0;
    if (k % 5 == 0)
      for (int i = 0; i < 2; ++i)
        tau[i] = std::clamp(40.0 * (v_target / r - rig.wheel_rate_radps(i)), -60.0, 60.0);
    ASSERT_TRUE(rig.run->step(tau[0], tau[1]).ok);
  }
  const double top_z = ramp.length_m * std::sin(ramp.angle_rad);
  const double axle_z = rig.run->data()->xpos[3 * rig.plant.ids.chassis_body + 2];
  std::printf("ramp: P at x %.3f m, axle height %.3f m (top %.3f m + r %.3f m)\n", rig.state().x_m,
              axle_z, top_z, r);
  EXPECT_WITHIN(axle_z, top_z + r, absolute(0.01));
  EXPECT_LT(std::abs(rig.state().v_mps), 0.02);
}

TEST(ChairContact, RelaxationTyreDrivesTheChairToTheServoSpeed) {
  ChairRig rig(road_with("relaxation"), 0.001);
  ASSERT_TRUE(rig.run->reset(0.0, 0.0, 0.0).ok);
  const double r = rig.plant.platform.r_m;
  double tau[2] = {0.0, 0.0};
  for (int k = 0; k < 4000; ++k) {
    if (k % 5 == 0)
      for (int i = 0; i < 2; ++i)
        tau[i] = std::clamp(40.0 * (1.0 / r - rig.wheel_rate_radps(i)), -60.0, 60.0);
    ASSERT_TRUE(rig.run->step(tau[0], tau[1]).ok);
  }
  // a servo on wheel speed with a small rolling loss: the chair settles just under 1 m/s
  EXPECT_WITHIN(rig.state().v_mps, 1.0, absolute(0.05));
  EXPECT_WITHIN(rig.state().w_radps, 0.0, absolute(1e-3));
}
