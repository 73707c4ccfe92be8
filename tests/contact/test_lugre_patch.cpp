// The coupled 2-D LuGre patch against the 1-D model of lugre.hpp and its steady state.
#include <gtest/gtest.h>

#include <cmath>

#include "wheeltwin/control/lugre.hpp"
#include "wheeltwin/control/lugre_patch.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace lugre = wheeltwin::control::lugre;
using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;
using wheeltwin::testing::Tolerance;

namespace {

lugre::PatchParams anisotropic() {
  lugre::PatchParams p;
  p.longitudinal = {300.0, 5.0, 0.005, 0.7, 0.9, 0.1};
  p.sigma0_lat_per_m = 200.0;
  p.sigma1_lat_s_per_m = 4.0;
  p.sigma2_lat_s_per_m = 0.002;
  return p;
}

}  // namespace

TEST(LugrePatch, ReducesExactlyToOneDimensionalLugreForLongitudinalSlip) {
  const lugre::PatchParams p = anisotropic();
  for (double theta : {1.0, 2.5, 5.0}) {
    double z1 = 0.0;
    Eigen::Vector2d z2 = Eigen::Vector2d::Zero();
    for (int k = 0; k < 400; ++k) {
      // a slip history that reverses and passes through zero
      const double v = 0.3 * std::sin(0.03 * k) - 0.05;
      const double z1_next = lugre::advance_z(p.longitudinal, theta, z1, v, 1e-3);
      const lugre::PatchStep s = lugre::step(p, theta, z2, Eigen::Vector2d(v, 0.0), 1e-3);
      EXPECT_WITHIN(s.z_m[0], z1_next, absolute(1e-15));
      EXPECT_EQ(s.z_m[1], 0.0);
      const double zd = (z1_next - z1) / 1e-3;
      EXPECT_WITHIN(s.z_dot_mps[0], zd, absolute(1e-12));
      // the force holds the step's mean deflection: the exact z(t) integrated by Simpson's rule
      const double a =
          theta * std::abs(v) / lugre::g(p.longitudinal, v) * p.longitudinal.sigma0_per_m;
      auto z_at = [&](double t) { return z1 * std::exp(-a * t) - v * std::expm1(-a * t) / a; };
      const int n = 200;
      double integral = z_at(0.0) + z_at(1e-3);
      for (int j = 1; j < n; ++j) integral += (j % 2 ? 4.0 : 2.0) * z_at(1e-3 * j / n);
      const double z_mean = integral * (1e-3 / n) / 3.0 / 1e-3;
      EXPECT_WITHIN(s.force_per_load[0], lugre::force_per_load(p.longitudinal, z_mean, zd, v),
                    absolute(1e-9));
      EXPECT_WITHIN(lugre::steady_force_per_load(p, theta, Eigen::Vector2d(v, 0.0))[0],
                    lugre::steady_force_per_load(p.longitudinal, theta, v), absolute(1e-15));
      z1 = z1_next;
      z2 = s.z_m;
    }
  }
}

TEST(LugrePatch, SteadySlidingLiesOnOneFrictionCircle) {
  const lugre::PatchParams p = anisotropic();
  const double theta = 2.0;
  for (double angle = 0.0; angle < 6.3; angle += 0.5) {
    const Eigen::Vector2d v = 0.4 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    Eigen::Vector2d z = Eigen::Vector2d::Zero();
    lugre::PatchStep s{};
    for (int k = 0; k < 2000; ++k) {
      s = lugre::step(p, theta, z, v, 1e-3);
      z = s.z_m;
    }
    // the Coulomb-Stribeck part sigma0 z has magnitude g(|v|)/theta along v
    const Eigen::Vector2d coulomb = lugre::stiffness(p).cwiseProduct(z);
    EXPECT_WITHIN(coulomb.norm(), lugre::g(p.longitudinal, 0.4) / theta, relative(1e-9));
    EXPECT_WITHIN(coulomb.dot(v) / (coulomb.norm() * v.norm()), 1.0, absolute(1e-9));
    const Eigen::Vector2d expect = lugre::steady_force_per_load(p, theta, v);
    EXPECT_WITHIN(s.force_per_load[0], expect[0], absolute(1e-9));
    EXPECT_WITHIN(s.force_per_load[1], expect[1], absolute(1e-9));
  }
}

TEST(LugrePatch, SlopeIsTheStepDerivativeOfTheForce) {
  const lugre::PatchParams p = anisotropic();
  const double h = 1e-7;
  for (const Eigen::Vector2d& v :
       {Eigen::Vector2d(0.2, -0.1), Eigen::Vector2d(-0.03, 0.01), Eigen::Vector2d(2.0, 0.5)}) {
    for (const Eigen::Vector2d& z : {Eigen::Vector2d(1e-3, -5e-4), Eigen::Vector2d(-2e-3, 3e-3)}) {
      const lugre::PatchStep s = lugre::step(p, 2.0, z, v, 1e-3);
      for (int i = 0; i < 2; ++i) {
        Eigen::Vector2d vp = v, vm = v;
        vp[i] += h;
        vm[i] -= h;
        const double fd = (lugre::step(p, 2.0, z, vp, 1e-3).force_per_load[i] -
                           lugre::step(p, 2.0, z, vm, 1e-3).force_per_load[i]) /
                          (2 * h);
        EXPECT_WITHIN(s.slope_s_per_m[i], fd, Tolerance{1e-6, 1e-5});
      }
    }
  }
}

TEST(LugrePatch, ZeroSlipKeepsTheDeflectionAndStaysFinite) {
  const lugre::PatchParams p = anisotropic();
  const Eigen::Vector2d z(2e-3, -1e-3);
  const lugre::PatchStep s = lugre::step(p, 3.0, z, Eigen::Vector2d::Zero(), 1e-3);
  EXPECT_EQ(s.z_m[0], z[0]);
  EXPECT_EQ(s.z_m[1], z[1]);
  EXPECT_WITHIN(s.force_per_load[0], 300.0 * 2e-3, absolute(1e-15));
  EXPECT_WITHIN(s.force_per_load[1], -200.0 * 1e-3, absolute(1e-15));
}
