// The traction and stability stage: the friction limit of one wheel against an analytic LuGre
// wheel, slip regulation, the load-margin guard, the reference governor on an infeasible
// circle, and the stage switched off leaving the loop as it was.
#include <gtest/gtest.h>

#include <cmath>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/lugre.hpp"
#include "wheeltwin/control/models/example_platform.hpp"
#include "wheeltwin/control/models/plant_simulator.hpp"
#include "wheeltwin/control/traction_stage.hpp"
#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

namespace {

constexpr double kRate = 200.0;
constexpr double kG = 9.81;

// the twin's tyre of the LuGre scenarios (a sharp Stribeck drop: a wheel past its peak breaks away)
wc::lugre::Params sharp_tyre() {
  wc::lugre::Params t;
  t.sigma0_per_m = 300.0;
  t.sigma1_s_per_m = 5.0;
  t.sigma2_s_per_m = 0.005;
  t.mu_c = 0.7;
  t.mu_s = 0.9;
  t.v_s_mps = 0.1;
  return t;
}

// a stage with the state's loads and theta, slip seen, the whole peak friction usable
wc::TractionStage stage_at_full_friction(double load_margin = 0.0) {
  wc::TractionConfig c;
  c.friction_use = 1.0;
  c.load_margin = load_margin;
  c.governor = false;
  wc::TractionSources src;
  src.loads_from_state = true;
  src.theta_from_state = true;
  src.eta_sees_slip = true;
  wc::TractionStage s;
  EXPECT_EQ(s.configure(wc::models::example_platform(), sharp_tyre(), c, src, kRate),
            wc::Status::kOk);
  return s;
}

wc::Measurements level_at_rest() {
  wc::Measurements m;
  m.accel_body_mps2 = {0.0, 0.0, kG};
  return m;
}

// one wheel of the example chair on the sharp tyre carrying its share of the body, body speed
// v and wheel speed w_wheel, integrated at 0.1 ms under a torque held over each 5 ms period
struct LugreWheel {
  wc::PlatformParams p = wc::models::example_platform();
  wc::lugre::Params tyre = sharp_tyre();
  double load_N = 500.0, theta = 2.0, body_kg = 0.5 * 160.0;
  double v = 0.0, w_wheel = 0.0, z = 0.0;

  double slip() const { return p.r_m * w_wheel - v; }
  void advance(double tau_Nm) {
    for (int i = 0; i < 50; ++i) {
      const double dt = 1e-4, vs = slip();
      const double z_dot = wc::lugre::z_dot(tyre, theta, z, vs);
      const double F = load_N * wc::lugre::force_per_load(tyre, z, z_dot, vs);
      z = wc::lugre::advance_z(tyre, theta, z, vs, dt);
      w_wheel += dt * (tau_Nm - p.r_m * F) / p.I_w_kgm2;
      v += dt * F / body_kg;
    }
  }
};

// the largest slip speed of the wheel over 2 s under a torque chosen each period by choose
template <typename Choose>
double peak_slip_over_2s(LugreWheel& wheel, Choose choose) {
  double peak = 0.0;
  for (int k = 0; k < 400; ++k) {
    wheel.advance(choose(wheel));
    peak = std::max(peak, std::abs(wheel.slip()));
  }
  return peak;
}

}  // namespace

TEST(TractionStage, FrictionLimitIsTheWheelRadiusTimesPeakFrictionOverThetaTimesLoad) {
  const wc::TractionStage s = stage_at_full_friction();
  // r mu_s / theta F_n, computed by hand: 0.17 m x 0.9 / 2 x 500 N
  EXPECT_WITHIN(s.friction_torque_Nm(500.0, 2.0), 38.25, relative(1e-12));
}

TEST(TractionStage, TorqueExactlyAtTheFrictionLimitPassesAndAboveItIsCut) {
  wc::TractionStage s = stage_at_full_friction();
  wc::PlantState st;
  st.normal_load_N = {500.0, 500.0};
  st.theta = {2.0, 2.0};
  const double limit = s.friction_torque_Nm(500.0, 2.0);
  const wc::Measurements m = level_at_rest();
  s.govern(wc::Reference{}, st, m);
  // a turn on the spot: no speed, so neither the lateral guard nor the sum acts
  const Eigen::Vector2d at = s.limit({limit, -limit}, st, m);
  EXPECT_EQ(at.x(), limit);
  EXPECT_EQ(at.y(), -limit);
  EXPECT_FALSE(s.report().limited);
  const Eigen::Vector2d above = s.limit({1.2 * limit, -limit}, st, m);
  EXPECT_WITHIN(above.x(), limit, relative(1e-12));
  EXPECT_WITHIN(above.y(), -limit, relative(1e-12));
  EXPECT_TRUE(s.report().limited);
}

TEST(TractionStage, AnalyticWheelHoldsAtTheCapBreaksAwayPastThePeakAndTheStageKeepsItGripping) {
  // the stage's cap with its default friction_use 0.9 of the peak r mu_s / theta F_n
  const double peak = 0.17 * 0.9 / 2.0 * 500.0;
  const double cap = 0.9 * peak;
  // at the cap the wheel and its body accelerate together below the slip onset (0.1 m/s)
  LugreWheel held;
  EXPECT_LT(peak_slip_over_2s(held, [&](const LugreWheel&) { return cap; }), 0.1);
  // at the peak itself the Stribeck drop lets it go, 30 % above it surely: the wheel spins up
  LugreWheel spun;
  EXPECT_GT(peak_slip_over_2s(spun, [&](const LugreWheel&) { return 1.3 * peak; }), 1.0);
  // the 1.3 x demand through the stage: cut to the cap, the wheel keeps gripping
  wc::TractionConfig c;
  c.load_margin = 0.0;
  c.governor = false;
  wc::TractionSources src;
  src.loads_from_state = true;
  src.theta_from_state = true;
  src.eta_sees_slip = true;
  wc::TractionStage s;
  ASSERT_EQ(s.configure(wc::models::example_platform(), sharp_tyre(), c, src, kRate),
            wc::Status::kOk);
  EXPECT_WITHIN(s.friction_torque_Nm(500.0, 2.0), cap, relative(1e-12));
  LugreWheel wheel;
  const double slip = peak_slip_over_2s(wheel, [&](const LugreWheel& w) {
    wc::PlantState st;
    st.normal_load_N = {w.load_N, w.load_N};
    st.theta = {w.theta, w.theta};
    st.eta = {w.v, 0.0};
    st.wheel_speed_radps = {w.w_wheel, w.w_wheel};
    s.govern(wc::Reference{}, st, level_at_rest());
    return s.limit({1.3 * peak, 1.3 * peak}, st, level_at_rest()).x();
  });
  EXPECT_LT(slip, 0.1);
}

TEST(TractionStage, SlipBeyondTheOnsetCutsTheTorqueInItsDirectionOnly) {
  wc::TractionStage s = stage_at_full_friction();
  wc::PlantState st;
  st.normal_load_N = {500.0, 500.0};
  st.theta = {1.0, 1.0};
  st.eta = {0.0, 0.0};
  // right wheel spinning forward at 0.175 m/s slip: half-way through the 0.15 m/s band
  st.wheel_speed_radps = {(0.1 + 0.075) / 0.17, 0.0};
  const wc::Measurements m = level_at_rest();
  s.govern(wc::Reference{}, st, m);
  const double cap = s.friction_torque_Nm(500.0, 1.0);
  EXPECT_WITHIN(s.limit({cap, -cap}, st, m).x(), 0.5 * cap, relative(1e-9));
  EXPECT_WITHIN(s.report().wheel_cap_Nm.x(), 0.5 * cap, relative(1e-9));
  // braking that wheel (against its slip) is not cut
  EXPECT_WITHIN(s.limit({-cap, cap}, st, m).x(), -cap, relative(1e-12));
}

TEST(TractionStage, GuardBoundsTheDriveTorqueThatWouldLiftTheCasters) {
  wc::TractionStage s = stage_at_full_friction(0.3);
  wc::PlantState st;
  st.normal_load_N = {5000.0, 5000.0};  // grip to spare: only the guard acts
  st.theta = {1.0, 1.0};
  const wc::Measurements m = level_at_rest();
  s.govern(wc::Reference{}, st, m);
  const wc::PlatformParams p = wc::models::example_platform();
  // casters keep 30 % of their static load: (1 - 0.3) x_G g / h of specific force, r m of it
  const double x_G = (p.m_kg - 2.0 * p.m_w_kg) * p.d_m / p.m_kg;
  const double sum_Nm = p.r_m * p.m_kg * 0.7 * x_G * kG / p.h_cg_m;
  const Eigen::Vector2d out = s.limit({100.0, 100.0}, st, m);
  EXPECT_WITHIN(out.sum(), sum_Nm, relative(1e-9));
  EXPECT_WITHIN(out.x(), out.y(), absolute(1e-12));
}

TEST(TractionStage, ConfiguredMassReplacesTheNominalInTheLoadsAndTheGuard) {
  // a 136 kg occupant in place of the nominal 75 kg: the static wheel load and the drive torque
  // that keeps the casters at their margin follow the loaded chair's mass and centre of mass
  const wc::PlatformParams p = wc::models::example_platform();
  const double mass = p.m_kg + 61.0;
  wc::TractionConfig c;
  c.friction_use = 1.0;
  c.load_margin = 0.3;
  c.governor = false;
  c.mass_kg = mass;
  wc::TractionSources src;
  src.loads_from_state = true;
  src.theta_from_state = true;
  src.eta_sees_slip = true;
  wc::TractionStage s;
  ASSERT_EQ(s.configure(p, sharp_tyre(), c, src, kRate), wc::Status::kOk);
  const double x_G = (mass - 2.0 * p.m_w_kg) * p.d_m / mass;
  const double wheel_N = 0.5 * mass * kG * (p.wheelbase_m - x_G) / p.wheelbase_m;
  EXPECT_WITHIN(s.static_wheel_load_N(), wheel_N, relative(1e-12));
  wc::PlantState st;
  st.normal_load_N = {5000.0, 5000.0};
  st.theta = {1.0, 1.0};
  const wc::Measurements m = level_at_rest();
  s.govern(wc::Reference{}, st, m);
  const double sum_Nm = p.r_m * mass * 0.7 * x_G * kG / p.h_cg_m;
  EXPECT_WITHIN(s.limit({200.0, 200.0}, st, m).sum(), sum_Nm, relative(1e-9));
  // a mass that leaves no body besides the wheels is refused
  c.mass_kg = 2.0 * p.m_w_kg;
  EXPECT_EQ(s.configure(p, sharp_tyre(), c, src, kRate), wc::Status::kInvalidParameter);
}

TEST(TractionStage, GovernorKeepsAnInfeasibleCircleOnItsPathAndFallsBehindTheClock) {
  // a 1 m circle at 1.5 m/s on theta = 3: the inner wheel cannot carry the turn's yaw moment
  // within its cap at full speed (docs/traction.md: at theta = 4, 0.35 m; not held)
  const wc::PlatformParams p = wc::models::example_platform();
  wc::models::PlantOptions po;
  po.theta = {3.0, 3.0};
  wc::models::PlantSimulator plant(p, po);
  wc::LoopConfig lc;
  lc.platform = p;
  lc.rate_hz = kRate;
  lc.state_source = wc::StateSource::kOracle;
  // the default change of the path rate, 0.3/s (1/s left 0.12 m here: it slows the reference
  // faster than the caps let the chair brake)
  ASSERT_EQ(lc.traction.rate_change_per_s, 0.3);
  wc::ControlLoop loop;
  ASSERT_EQ(loop.configure(lc, "kanayama", wc::GainSet{}), wc::Status::kOk);
  const wc::ConstantSpeedTrajectory ref(Eigen::Vector3d::Zero(), 1.5, 1.5);
  plant.reset(Eigen::Vector3d::Zero(), {1.5, 1.5});
  ASSERT_EQ(loop.reset(Eigen::Vector3d::Zero(), 0.0), wc::Status::kOk);
  const Eigen::Vector2d centre(0.0, 1.0);
  double worst_cross_track_m = 0.0, rate_sum = 0.0;
  int rate_n = 0;
  for (int k = 1; k <= 12 * 200; ++k) {
    const wc::Oracle o = plant.oracle();
    const wc::Command c = loop.step(plant.measurements(), &o, ref.at(plant.t_s()));
    ASSERT_TRUE(wc::is_usable(c.status)) << k;
    plant.advance(c.torque_Nm, 1.0 / kRate);
    const double cross_track = std::abs((plant.pose_P().head<2>() - centre).norm() - 1.0);
    if (plant.t_s() > 3.0) {
      worst_cross_track_m = std::max(worst_cross_track_m, cross_track);
      rate_sum += loop.traction().report().path_rate;
      ++rate_n;
    }
  }
  EXPECT_LT(worst_cross_track_m, 0.05);
  // slowed below the full speed, behind the clock
  EXPECT_LT(rate_sum / rate_n, 0.9);
  EXPECT_GT(loop.traction().report().reference_delay_s, 1.0);
  EXPECT_TRUE(loop.traction().report().governing);
}

TEST(TractionStage, SwitchedOffTheLoopGivesTheLawsTorqueThroughTheLimitsOnly) {
  // the same law alone, then the slew and magnitude limits by hand: identical to the bit
  const wc::PlatformParams p = wc::models::example_platform();
  wc::models::PlantOptions po;
  po.theta = {4.0, 4.0};
  wc::models::PlantSimulator plant(p, po);
  wc::LoopConfig lc;
  lc.platform = p;
  lc.rate_hz = kRate;
  lc.state_source = wc::StateSource::kOracle;
  lc.traction.enabled = false;
  wc::ControlLoop loop;
  ASSERT_EQ(loop.configure(lc, "kanayama", wc::GainSet{}), wc::Status::kOk);
  EXPECT_FALSE(loop.traction().enabled());
  auto law = wc::make_law("kanayama");
  ASSERT_EQ(law->configure(p, wc::GainSet{}), wc::Status::kOk);
  const wc::ConstantSpeedTrajectory ref(Eigen::Vector3d::Zero(), 1.5, 1.5);
  plant.reset(Eigen::Vector3d(0.0, 0.3, 0.0));
  ASSERT_EQ(loop.reset(Eigen::Vector3d(0.0, 0.3, 0.0), 0.0), wc::Status::kOk);
  Eigen::Vector2d last = Eigen::Vector2d::Zero();
  const double step = lc.torque_rate_limit_Nmps / kRate;
  for (int k = 1; k <= 600; ++k) {
    const wc::Oracle o = plant.oracle();
    const wc::Reference r = ref.at(plant.t_s());
    const wc::Command c = loop.step(plant.measurements(), &o, r);
    wc::PlantState st = loop.state();
    Eigen::Vector2d tau;
    ASSERT_EQ(law->compute(st, r, 1.0 / kRate, &tau), wc::Status::kOk);
    Eigen::Vector2d applied;
    for (int i = 0; i < 2; ++i) {
      applied[i] = std::clamp(std::clamp(tau[i], last[i] - step, last[i] + step),
                              -lc.torque_limit_Nm, lc.torque_limit_Nm);
    }
    law->on_applied(applied);
    last = applied;
    ASSERT_EQ(c.torque_Nm.x(), applied.x()) << k;
    ASSERT_EQ(c.torque_Nm.y(), applied.y()) << k;
    plant.advance(c.torque_Nm, 1.0 / kRate);
  }
}

TEST(TractionStage, OutOfRangeParametersAreRefused) {
  for (const wc::TractionParameter& p : wc::traction_parameters()) {
    wc::TractionConfig c;
    c.*p.field = p.max * 2.0 + 1.0;
    wc::TractionStage s;
    EXPECT_EQ(s.configure(wc::models::example_platform(), sharp_tyre(), c, {}, kRate),
              wc::Status::kInvalidParameter)
        << p.key;
  }
}
