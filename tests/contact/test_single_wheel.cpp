// Validation 1, 2 and 5 on a single wheel in MuJoCo: the LuGre tyre inside the step against
// an independent fine-step RK4 integration of the same equations, its steady state, and the
// presliding hysteresis of a reversing slip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "single_wheel_rig.hpp"
#include "wheeltwin/control/models/single_wheel_model.hpp"
#include "wheeltwin/testing/tolerance.hpp"

using wheeltwin::contact::testing::dissertation_tyre;
using wheeltwin::contact::testing::indoor_tyre;
using wheeltwin::contact::testing::RigSpec;
using wheeltwin::contact::testing::SingleWheelRig;
using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;
namespace models = wheeltwin::control::models;

namespace {

// a torque step in the rig next to RK4 of the same equations. MuJoCo applies the tyre force
// constant over each step, so the rig's force of a step is compared with the RK4 force
// averaged over that step (trapezoid over its 20 sub-steps): the same impulse. Returns the
// worst relative difference after the first 50 ms and after 200 ms, and the traction at the end
struct StepResult {
  double worst_rel = 0.0;       // after 50 ms
  double worst_rel_late = 0.0;  // after 200 ms
  double traction_N = 0.0;
  double traction_rk4_N = 0.0;
};

StepResult torque_step_against_rk4(double theta, double tau_Nm, double duration_s,
                                   double timestep_s) {
  RigSpec spec;
  spec.timestep_s = timestep_s;
  SingleWheelRig rig(spec, dissertation_tyre(), theta);
  rig.settle(0.3);

  // the same equations, integrated independently at a 20 times finer step
  models::SingleWheelModel::Params p;
  p.J_kgm2 = spec.wheel_inertia_kgm2;
  p.M_kg = spec.total_mass_kg;
  p.r_m = rig.rolling_radius_m();
  p.normal_load_N = rig.normal_load_N();
  p.theta = theta;
  p.tyre = dissertation_tyre().lugre.longitudinal;
  const models::SingleWheelModel ode(p);
  models::SingleWheelModel::State x(rig.spin_radps(), rig.speed_mps(), rig.bristle_m());

  const double dt = spec.timestep_s;
  const int sub = 20;
  const long n = std::lround(duration_s / dt);
  StepResult out;
  for (long k = 1; k <= n; ++k) {
    rig.step(tau_Nm);
    double impulse = 0.5 * ode.friction_force(x);
    for (int s = 0; s < sub; ++s) {
      x = ode.rk4_step(x, tau_Nm, dt / sub);
      impulse += (s + 1 == sub ? 0.5 : 1.0) * ode.friction_force(x);
    }
    if (k * dt < 0.05) continue;
    const double f_ode = impulse / sub;
    const double rel = std::abs(rig.friction_N() - f_ode) / std::abs(f_ode);
    out.worst_rel = std::max(out.worst_rel, rel);
    if (k * dt >= 0.2) out.worst_rel_late = std::max(out.worst_rel_late, rel);
  }
  out.traction_N = rig.friction_N();
  out.traction_rk4_N = ode.friction_force(x);
  std::printf(
      "dt %.2f ms, theta %.0f: traction at %.1f s %.1f N (RK4 %.1f N, load %.1f N), worst "
      "|F - F_rk4| / F_rk4 after 50 ms: %.2f %%, after 200 ms: %.2f %%\n",
      1e3 * dt, theta, duration_s, rig.friction_N(), ode.friction_force(x), rig.normal_load_N(),
      100.0 * out.worst_rel, 100.0 * out.worst_rel_late);
  return out;
}

}  // namespace

TEST(SingleWheel, TorqueStepMatchesRk4WithinTwoPercentAfterFiftyMillisecondsAtTheTwinsStep) {
  // at the twin's 1 ms step, for every road condition; the hardest stretch is the break-away
  // at theta 4 and 5 between 50 and about 70 ms (the force falls from 470 to 65 N in 25 ms),
  // measured worst 0.9 % there with the tyre's two-pass solve
  StepResult r[6];
  for (int theta = 1; theta <= 5; ++theta) {
    r[theta] = torque_step_against_rk4(theta, 100.0, 0.5, 0.001);
    EXPECT_LE(r[theta].worst_rel, 0.02) << theta;
    EXPECT_WITHIN(r[theta].traction_N, r[theta].traction_rk4_N, relative(0.02)) << theta;
  }
  // Fig. 3.3: at theta = 2 the traction is about half that at theta = 1
  std::printf("traction ratio theta 2 / theta 1: %.3f\n", r[2].traction_N / r[1].traction_N);
  EXPECT_WITHIN(r[2].traction_N / r[1].traction_N, 0.5, absolute(0.15));
}

TEST(SingleWheel,
     TorqueStepMatchesRk4WithinTwoPercentAfterFiftyMillisecondsAtHalfAMillisecondStep) {
  for (int theta = 1; theta <= 5; ++theta) {
    const StepResult r = torque_step_against_rk4(theta, 100.0, 0.5, 0.0005);
    EXPECT_LE(r.worst_rel, 0.02) << theta;
  }
}

TEST(SingleWheel, ConstantSlipSweepGivesTheSteadyStateFormula) {
  // a flywheel of huge inertia holds the slip speed; the cart is fixed, so slip = r w
  RigSpec spec;
  spec.wheel_inertia_kgm2 = 1e5;
  spec.cart_fixed_in_x = true;
  const wheeltwin::scenario::TyreSpec tyre = indoor_tyre();
  const auto& p = tyre.lugre.longitudinal;
  for (double theta : {1.0, 2.0, 4.0}) {
    for (double v : {-2.0, -0.3, -0.02, 0.01, 0.05, 0.2, 1.0, 3.0}) {
      SingleWheelRig rig(spec, tyre, theta);
      rig.settle(0.2);
      const double r = rig.rolling_radius_m();
      rig.set_spin_radps(v / r);
      for (int k = 0; k < 1500; ++k) {
        rig.step(0.0);
        rig.set_spin_radps(v / r);
      }
      const double sgn = v > 0 ? 1.0 : -1.0;
      const double expect =
          rig.normal_load_N() *
          (wheeltwin::control::lugre::g(p, v) / theta * sgn + p.sigma2_s_per_m * v);
      EXPECT_WITHIN(rig.friction_N(), expect, relative(0.01)) << "theta " << theta << " v " << v;
    }
  }
}

TEST(SingleWheel, SlipReversalTracesAPresidingHysteresisLoop) {
  // small back-and-forth rolling of a flywheel on a fixed cart: displacement x = r * angle
  RigSpec spec;
  spec.wheel_inertia_kgm2 = 1e5;
  spec.cart_fixed_in_x = true;
  SingleWheelRig rig(spec, indoor_tyre(), 1.0);
  rig.settle(0.2);
  const double r = rig.rolling_radius_m();
  const double amp_m = 0.004, omega = 2.0 * M_PI;  // 4 mm, 1 Hz: beyond presliding (3 mm)
  double x = 0.0, area = 0.0, f_prev = 0.0;
  double f_up_at_zero = 0.0, f_down_at_zero = 0.0, f_max = 0.0;
  const double dt = spec.timestep_s;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * dt;
    const double v = amp_m * omega * std::cos(omega * t);
    rig.set_spin_radps(v / r);
    rig.step(0.0);
    const double x_next = x + v * dt;
    const double f = rig.friction_N();
    if (t >= 1.0) {
      // the force opposes the patch motion: work of the tyre on the ground is dissipation
      area += 0.5 * (f + f_prev) * (x_next - x);
      if (x < 0.0 && x_next >= 0.0) f_up_at_zero = f;
      if (x > 0.0 && x_next <= 0.0) f_down_at_zero = f;
      f_max = std::max(f_max, std::abs(f));
    }
    x = x_next;
    f_prev = f;
  }
  std::printf(
      "hysteresis: F at x = 0 going up %.1f N, going down %.1f N, loop area %.3f J "
      "per 2 cycles, peak %.1f N\n",
      f_up_at_zero, f_down_at_zero, area, f_max);
  // two branches through x = 0 with opposite forces, a loop of positive area
  EXPECT_GT(f_up_at_zero, 0.3 * f_max);
  EXPECT_LT(f_down_at_zero, -0.3 * f_max);
  EXPECT_GT(area, 0.0);
}
