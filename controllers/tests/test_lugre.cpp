// LuGre friction: exact bristle update, steady sliding, symmetry and hysteresis.
#include <gtest/gtest.h>

#include <cmath>

#include "wheeltwin/control/lugre.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace lugre = wheeltwin::control::lugre;
using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;
using wheeltwin::testing::within;

namespace {

// fine classic RK4 of z' = v - theta sigma0 |v| / h(v) z with v frozen
double rk4_z(const lugre::Params& p, double theta, double z, double v, double dt, int n) {
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const double k1 = lugre::z_dot(p, theta, z, v);
    const double k2 = lugre::z_dot(p, theta, z + 0.5 * h * k1, v);
    const double k3 = lugre::z_dot(p, theta, z + 0.5 * h * k2, v);
    const double k4 = lugre::z_dot(p, theta, z + h * k3, v);
    z += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return z;
}

}  // namespace

TEST(Lugre, ExactBristleUpdateMatchesFineRk4) {
  const lugre::Params p;
  for (double theta : {1.0, 2.0, 5.0}) {
    for (double v : {-2.0, -0.3, -1e-3, 1e-3, 0.05, 0.3, 4.0}) {
      for (double z0 : {-0.02, 0.0, 0.01}) {
        for (double dt : {1e-3, 5e-3, 0.1}) {
          const double exact = lugre::advance_z(p, theta, z0, v, dt);
          const double rk4 = rk4_z(p, theta, z0, v, dt, 20000);
          EXPECT_TRUE(within(exact, rk4, absolute(1e-12), "advance_z"))
              << "theta " << theta << " v " << v << " z0 " << z0 << " dt " << dt;
        }
      }
    }
  }
}

TEST(Lugre, BristleHoldsAtZeroSlip) {
  const lugre::Params p;
  EXPECT_EQ(lugre::advance_z(p, 2.0, 0.0123, 0.0, 10.0), 0.0123);
  EXPECT_EQ(lugre::z_dot(p, 2.0, 0.0123, 0.0), 0.0);
}

TEST(Lugre, SteadySlidingForceIsStribeckOverThetaPlusViscous) {
  const lugre::Params p;
  for (double theta : {1.0, 2.0}) {
    for (double v : {-3.0, -0.2, 0.01, 0.5, 8.0}) {
      // relax the bristle for a long time at frozen slip
      const double z = lugre::advance_z(p, theta, 0.0, v, 100.0);
      EXPECT_WITHIN(lugre::z_dot(p, theta, z, v), 0.0, absolute(1e-12));
      const double expected = lugre::g(p, v) / theta * (v > 0 ? 1.0 : -1.0) + p.sigma2_s_per_m * v;
      EXPECT_WITHIN(lugre::ode_force_per_load(p, theta, z, v), expected, relative(1e-10));
      EXPECT_WITHIN(lugre::steady_force_per_load(p, theta, v), expected, relative(1e-14));
    }
  }
  // theta = 2 halves the dry-road friction (sigma2 aside)
  const double v = 0.4;
  EXPECT_WITHIN(lugre::steady_force_per_load(p, 2.0, v) - p.sigma2_s_per_m * v,
                0.5 * (lugre::steady_force_per_load(p, 1.0, v) - p.sigma2_s_per_m * v),
                relative(1e-14));
}

TEST(Lugre, ForceIsOddInSlipSpeed) {
  const lugre::Params p;
  for (double v : {0.0, 1e-4, 0.1, 2.0}) {
    for (double z : {0.0, 3e-3, -7e-3}) {
      EXPECT_WITHIN(lugre::ode_force_per_load(p, 2.0, -z, -v),
                    -lugre::ode_force_per_load(p, 2.0, z, v), absolute(1e-15));
      EXPECT_WITHIN(lugre::advance_z(p, 2.0, -z, -v, 0.01), -lugre::advance_z(p, 2.0, z, v, 0.01),
                    absolute(1e-15));
    }
    EXPECT_WITHIN(lugre::steady_force_per_load(p, 1.0, -v),
                  -lugre::steady_force_per_load(p, 1.0, v), absolute(1e-15));
  }
}

TEST(Lugre, ForceShowsHysteresisOnSlipReversal) {
  // slip speed v = A sin(2 pi f t): at the v = 0 crossings the bristle still remembers the
  // previous direction, so the force there has the sign of the slip before the crossing
  const lugre::Params p;
  const double A = 0.5, f = 1.0, dt = 1e-4;
  double z = 0.0, force_rising = 0.0, force_falling = 0.0;
  for (int k = 0; k < static_cast<int>(3.0 / (f * dt)); ++k) {
    const double t = k * dt;
    const double v_mid = A * std::sin(2.0 * M_PI * f * (t + 0.5 * dt));
    z = lugre::advance_z(p, 1.0, z, v_mid, dt);
    const double t1 = t + dt;
    const double phase = std::fmod(f * t1, 1.0);
    if (std::abs(phase - 0.0) < 0.5 * f * dt || std::abs(phase - 1.0) < 0.5 * f * dt) {
      force_rising = lugre::force_per_load(p, z, 0.0, 0.0);
    }
    if (std::abs(phase - 0.5) < 0.5 * f * dt) force_falling = lugre::force_per_load(p, z, 0.0, 0.0);
  }
  const double coulomb = p.mu_c;
  EXPECT_LT(force_rising, -0.5 * coulomb);
  EXPECT_GT(force_falling, 0.5 * coulomb);
}
