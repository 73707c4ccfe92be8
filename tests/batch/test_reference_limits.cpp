// The reference's friction and load-margin classification against hand-computed load
// transfer of a chair with round numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "wheeltwin/run/reference_limits.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::run {
namespace {

using wheeltwin::testing::absolute;

constexpr double kG = 9.81;

// 100 kg, centre of gravity 0.1 m ahead of P and 0.5 m high, track 2 x 0.25 m, casters 0.5 m
// ahead with the same track, yaw inertia 10 kg m^2
ChairStatics round_chair() {
  return ChairStatics{.m_kg = 100,
                      .com_x_m = 0.1,
                      .com_h_m = 0.5,
                      .track_half_m = 0.25,
                      .caster_x_m = 0.5,
                      .caster_half_m = 0.25,
                      .yaw_inertia_kgm2 = 10};
}

scenario::RoadSpec lugre_road(double theta) {
  scenario::RoadSpec r;
  r.contact = scenario::ContactKind::kLugre;
  r.theta = theta;
  return r;
}

TEST(ReferenceLimits, AtRestOnTheLevelTheCastersCarryTheMomentShare) {
  const WheelDemand d = wheel_demand(round_chair(), scenario::RoadSpec{}, 0, 0, 0, 0, 0);
  // front: m g x_c / x_f = 100 g 0.2 split in two; rear the rest
  EXPECT_WITHIN(d.load_N[2], 0.5 * 100 * kG * 0.2, absolute(1e-9));
  EXPECT_WITHIN(d.load_N[0], 0.5 * 100 * kG * 0.8, absolute(1e-9));
  EXPECT_WITHIN(d.fx_N[0], 0.0, absolute(1e-12));
}

TEST(ReferenceLimits, HoldingOnAnUphillSlopeUnloadsTheCasters) {
  scenario::RoadSpec road;
  road.slope_rad = 0.1;
  const WheelDemand d = wheel_demand(round_chair(), road, 0, 0, 0, 0, 0);
  // the wheels hold m g sin a; the casters lose fx h / x_f
  const double fx = 100 * kG * std::sin(0.1);
  const double front = (100 * kG * std::cos(0.1) * 0.1 - fx * 0.5) / 0.5;
  EXPECT_WITHIN(d.fx_N[0] + d.fx_N[1], fx, absolute(1e-9));
  EXPECT_WITHIN(d.load_N[2] + d.load_N[3], front, absolute(1e-9));
}

TEST(ReferenceLimits, ASteadyLeftTurnLoadsTheOuterRightWheel) {
  // v 1 m/s, w 1 rad/s: a_y at C = 1 m/s^2 (no yaw acceleration), the side force on the
  // drive wheels m a_y = 100 N, roll moment 50 N m shared by load
  const WheelDemand d = wheel_demand(round_chair(), scenario::RoadSpec{}, 1, 1, 0, 0, 0);
  const double ax = -0.1;  // centripetal at C along x: -x_c w^2
  const double fx = 100 * ax;
  const double n = 100 * kG, front = (n * 0.1 - fx * 0.5) / 0.5, rear = n - front;
  const double k = rear / n * 100 * 0.5 / 0.5;
  EXPECT_WITHIN(d.load_N[0], 0.5 * rear + k, absolute(1e-9));
  EXPECT_WITHIN(d.load_N[1], 0.5 * rear - k, absolute(1e-9));
  EXPECT_WITHIN(d.fy_N[0] + d.fy_N[1], 100.0, absolute(1e-9));
}

// rows of a constant reference (v, w) from the origin, every 0.01 s for 2 s
std::vector<Row> constant_reference(double v, double w) {
  std::vector<Row> rows;
  for (int i = 0; i <= 200; ++i) {
    Row r;
    r.t_s = 0.01 * i;
    const double th = w * r.t_s;
    r.ref.pose = w != 0 ? Eigen::Vector3d(v / w * std::sin(th), v / w * (1 - std::cos(th)), th)
                        : Eigen::Vector3d(v * r.t_s, 0, 0);
    r.ref.eta = Eigen::Vector2d(v, w);
    r.eta = r.ref.eta;  // the chair already moving with it
    rows.push_back(r);
  }
  return rows;
}

TEST(ReferenceLimits, FrictionUseIsTheWorstDriveWheelsDemandOverMuOverTheta) {
  const ChairStatics c = round_chair();
  const auto rows = constant_reference(1.0, 1.0);
  const WheelDemand d = wheel_demand(c, lugre_road(1.0), 1, 1, 0, 0, 0);
  const double mu_s = scenario::TyreSpec{}.lugre.longitudinal.mu_s;
  double use = 0;
  for (int w = 0; w < 2; ++w)
    use = std::max(use, std::hypot(d.fx_N[w], d.fy_N[w]) / (mu_s * d.load_N[w]));
  const ReferenceLimits dry = classify_reference(rows, c, lugre_road(1.0));
  EXPECT_WITHIN(dry.friction_use_max, use, absolute(1e-9));
  EXPECT_TRUE(dry.feasible);
  // theta divides the peak friction: just past kFeasibleFrictionUse the same turn is
  // infeasible from its first instant, just inside it is feasible
  const double theta_limit = kFeasibleFrictionUse / use;
  const ReferenceLimits slippery = classify_reference(rows, c, lugre_road(1.01 * theta_limit));
  EXPECT_WITHIN(slippery.friction_use_max, 1.01 * kFeasibleFrictionUse, absolute(1e-9));
  EXPECT_FALSE(slippery.feasible);
  EXPECT_WITHIN(slippery.first_infeasible_t_s, 0.0, absolute(1e-12));
  EXPECT_TRUE(classify_reference(rows, c, lugre_road(0.99 * theta_limit)).feasible);
}

TEST(ReferenceLimits, AReferenceStartingAtSpeedWhileTheChairStandsIsInfeasible) {
  // 0.5 m/s from rest within one 10 ms interval: 50 m/s^2, beyond any tyre
  auto rows = constant_reference(0.5, 0.0);
  EXPECT_TRUE(classify_reference(rows, round_chair(), lugre_road(1.0)).feasible);
  rows.front().eta = Eigen::Vector2d::Zero();
  const ReferenceLimits r = classify_reference(rows, round_chair(), lugre_road(1.0));
  EXPECT_FALSE(r.feasible);
  EXPECT_WITHIN(r.first_infeasible_t_s, 0.0, absolute(1e-12));
}

TEST(ReferenceLimits, ATurnThatUnloadsTheInnerWheelBeyondTheMarginIsInfeasible) {
  // 3 m/s at 1.6 rad/s: a_y = 4.8 m/s^2 leaves the inner drive wheel 8 N of its 392 N
  // (by hand: rear 759 N, roll transfer 372 N), 2 % < kFeasibleLoadFraction
  const ReferenceLimits r =
      classify_reference(constant_reference(3.0, 1.6), round_chair(), scenario::RoadSpec{});
  EXPECT_WITHIN(r.load_fraction_min, 8.1 / 392.4, absolute(0.002));
  EXPECT_FALSE(r.feasible);
}

}  // namespace
}  // namespace wheeltwin::run
