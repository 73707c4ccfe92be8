// Load transfer: the drive-wheel loads of a parked, accelerating and turning chair against
// the force and moment balance of the rigid chair on its four contacts, written out here.
#include <gtest/gtest.h>

#include <cmath>

#include "wheeltwin/control/load_transfer.hpp"
#include "wheeltwin/control/models/example_platform.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

namespace {

wc::LoadGeometry geometry(double roll_share = 0.0) {
  wc::LoadGeometry g;
  EXPECT_EQ(wc::make_load_geometry(wc::models::example_platform(), roll_share, &g),
            wc::Status::kOk);
  return g;
}

// residuals of the balance about the centre of mass for drive loads N and caster axle load
// N_c = m f_z - N_r - N_l: pitch x_G N_a - (L - x_G) N_c - h m f_x, roll about the drive
// axle's share R (N_r - N_l) - share h m f_y
void expect_balanced(const wc::LoadGeometry& g, const Eigen::Vector3d& f,
                     const Eigen::Vector2d& N) {
  const double m = g.m_kg, L = g.wheelbase_m, x = g.x_G_m, h = g.h_m;
  const double N_a = N.sum(), N_c = m * f.z() - N_a;
  EXPECT_WITHIN(x * N_a - (L - x) * N_c, h * m * f.x(), absolute(1e-9));
  EXPECT_WITHIN(g.R_m * (N.x() - N.y()), g.roll_share * h * m * f.y(), absolute(1e-9));
}

}  // namespace

TEST(LoadTransfer, ParkedOnLevelGroundTheAxleCarriesTheStaticShareEvenly) {
  const wc::LoadGeometry g = geometry();
  const wc::PlatformParams p = wc::models::example_platform();
  const Eigen::Vector3d f = wc::com_specific_force(g, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.81);
  EXPECT_WITHIN(f.z(), 9.81, absolute(0.0));
  const Eigen::Vector2d N = wc::drive_wheel_loads(g, f);
  // x_G = (160 - 6) 0.15 / 160 = 0.144375 m; axle share (0.45 - x_G) / 0.45
  const double x_G = (p.m_kg - 2.0 * p.m_w_kg) * p.d_m / p.m_kg;
  EXPECT_WITHIN(g.x_G_m, 0.144375, absolute(1e-12));
  EXPECT_WITHIN(N.x(), 0.5 * 160.0 * 9.81 * (0.45 - x_G) / 0.45, relative(1e-12));
  EXPECT_WITHIN(N.y(), N.x(), absolute(0.0));
  EXPECT_WITHIN(g.roll_share, (0.45 - x_G) / 0.45, relative(1e-12));
  expect_balanced(g, f, N);
}

TEST(LoadTransfer, SteadyTurnLoadsTheOuterWheelByTheRollMoment) {
  // T5.1's circle: v 1.5 m/s, w 1 rad/s to the left; the right wheel is outside
  const wc::LoadGeometry g = geometry(0.84);
  const Eigen::Vector3d f = wc::com_specific_force(g, 1.5, 1.0, 0.0, 0.0, 0.0, 0.0, 9.81);
  // centripetal acceleration of C: v w to the left, x_G w^2 backwards
  EXPECT_WITHIN(f.y(), 1.5, absolute(1e-12));
  EXPECT_WITHIN(f.x(), -g.x_G_m, absolute(1e-12));
  const Eigen::Vector2d N = wc::drive_wheel_loads(g, f);
  // difference 0.84 m h a_y / R = 0.84 160 0.45 1.5 / 0.28 = 324 N, outer above inner
  EXPECT_WITHIN(N.x() - N.y(), 0.84 * 160.0 * 0.45 * 1.5 / 0.28, relative(1e-12));
  expect_balanced(g, f, N);
  // a right turn mirrors it
  const Eigen::Vector2d M =
      wc::drive_wheel_loads(g, wc::com_specific_force(g, 1.5, -1.0, 0.0, 0.0, 0.0, 0.0, 9.81));
  EXPECT_WITHIN(M.x(), N.y(), relative(1e-12));
  EXPECT_WITHIN(M.y(), N.x(), relative(1e-12));
}

TEST(LoadTransfer, AcceleratingOrFacingUphillLoadsTheDriveAxle) {
  const wc::LoadGeometry g = geometry();
  const Eigen::Vector2d parked =
      wc::drive_wheel_loads(g, wc::com_specific_force(g, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 9.81));
  // 1 m/s^2 forward moves m h a / L = 160 N onto the axle, 80 N a wheel
  const Eigen::Vector3d fa = wc::com_specific_force(g, 0.5, 0.0, 1.0, 0.0, 0.0, 0.0, 9.81);
  const Eigen::Vector2d accel = wc::drive_wheel_loads(g, fa);
  EXPECT_WITHIN(accel.x() - parked.x(), 0.5 * 160.0 * 0.45 * 1.0 / 0.45, relative(1e-12));
  expect_balanced(g, fa, accel);
  // parked nose up on a 10 % slope (pitch negative): gravity's share along the slope does
  // the same, the normal share shrinks by cos(pitch)
  const double pitch = -std::atan(0.1);
  const Eigen::Vector3d fs = wc::com_specific_force(g, 0.0, 0.0, 0.0, 0.0, 0.0, pitch, 9.81);
  EXPECT_WITHIN(fs.x(), 9.81 * std::sin(std::atan(0.1)), relative(1e-12));
  EXPECT_WITHIN(fs.z(), 9.81 * std::cos(pitch), relative(1e-12));
  const Eigen::Vector2d slope = wc::drive_wheel_loads(g, fs);
  EXPECT_GT(slope.x(), parked.x());
  expect_balanced(g, fs, slope);
  // rolled with the left side up (roll positive): the right wheel takes more
  const Eigen::Vector3d fr = wc::com_specific_force(g, 0.0, 0.0, 0.0, 0.0, 0.1, 0.0, 9.81);
  const Eigen::Vector2d rolled = wc::drive_wheel_loads(g, fr);
  EXPECT_GT(rolled.x(), rolled.y());
  expect_balanced(g, fr, rolled);
}

TEST(LoadTransfer, JacobianMatchesTheLoadsChange) {
  const wc::LoadGeometry g = geometry(0.7);
  const Eigen::Vector3d f(0.3, -0.8, 9.7);
  const Eigen::Matrix2d J = wc::drive_wheel_load_jacobian(g);
  const Eigen::Vector3d df(0.01, 0.02, 0.0);
  const Eigen::Vector2d change = wc::drive_wheel_loads(g, f + df) - wc::drive_wheel_loads(g, f);
  const Eigen::Vector2d predicted = J * df.head<2>();
  EXPECT_WITHIN(change.x(), predicted.x(), relative(1e-9));
  EXPECT_WITHIN(change.y(), predicted.y(), relative(1e-9));
}

TEST(LoadTransfer, GeometryWithoutHeightOrWheelbaseIsRejected) {
  wc::PlatformParams p = wc::models::example_platform();
  wc::LoadGeometry g;
  p.h_cg_m = 0.0;
  EXPECT_EQ(wc::make_load_geometry(p, 0.0, &g), wc::Status::kInvalidParameter);
  p = wc::models::example_platform();
  p.wheelbase_m = 0.1;  // casters behind the centre of mass
  EXPECT_EQ(wc::make_load_geometry(p, 0.0, &g), wc::Status::kInvalidParameter);
  EXPECT_EQ(wc::make_load_geometry(wc::models::example_platform(), 1.5, &g),
            wc::Status::kInvalidParameter);
}
