// The fault scenarios of scenarios/faults/ end to end through the chair runtime (SIL):
// command loss stops the chair as the watchdog and the emergency deceleration predict,
// the e-stop cuts the drive within one period, over-temperature latches, an appearing
// obstacle stops the chair before contact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sil_harness.hpp"
#include "wheeltwin/batch/run_plan.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::faults::test {
namespace {

using wheeltwin::testing::absolute;

constexpr double kPeriod_s = 0.005;  // the scenarios' 200 Hz control

// the scenario of a Monte Carlo study file at its nominal values (the study block dropped)
scenario::Scenario load_without_study(const std::filesystem::path& file) {
  YAML::Node root = YAML::LoadFile(file.string());
  root.remove("monte_carlo");
  return scenario::parse_scenario_node(root, file.string(), file.parent_path(), "");
}

// index of the first period at or after t_s
std::size_t period_at(const ObservedRun& r, double t_s) {
  std::size_t k = 0;
  while (k < r.periods.size() && r.periods[k].t_s < t_s - 1e-9) ++k;
  return k;
}

// the last log row at or before t_s
const run::Row& row_at(const ObservedRun& r, double t_s) {
  std::size_t i = 0;
  while (i + 1 < r.rows.size() && r.rows[i + 1].t_s <= t_s + 1e-9) ++i;
  return r.rows[i];
}

// the chair's speed in the log row nearest t_s [m/s]
double speed_at(const ObservedRun& r, double t_s) {
  return row_at(r, t_s).eta.x();
}

// command loss at t_loss: the watchdog trips once the last command is command_timeout_s
// old, the setpoint ramps to rest at the emergency deceleration; the chair's travel from
// the loss is v0 (t_trip - t_loss) + v0^2 / (2 a_em), with v0 its speed at the loss
void check_command_loss(const char* file, double tolerance_m) {
  const scenario::Scenario s = load_without_study(fault_scenario(file));
  const double t_loss = s.faults.at(0).start_s;
  const ObservedRun r = run_observed(s);
  ASSERT_FALSE(r.twin.diverged || r.twin.tipped || r.twin.aborted) << r.twin.cause;
  const runtime::SafetyLimits& lim = r.limits;

  const std::size_t k_loss = period_at(r, t_loss);
  ASSERT_LT(k_loss, r.periods.size());
  std::size_t k_trip = k_loss, k_zero = k_loss;
  while (k_trip < r.periods.size() && !(r.periods[k_trip].safety.faults & runtime::kFaultWatchdog))
    ++k_trip;
  k_zero = k_trip;
  while (k_zero < r.periods.size() && r.periods[k_zero].safety.setpoint.x() != 0.0) ++k_zero;
  ASSERT_LT(k_zero, r.periods.size()) << "the setpoint never reached rest";
  const double t_trip = r.periods[k_trip].t_s, t_zero = r.periods[k_zero].t_s;
  const double v0 = speed_at(r, t_loss);

  // the watchdog: stale after command_timeout_s (the last command came one period before)
  EXPECT_WITHIN(t_trip - t_loss, lim.command_timeout_s, absolute(kPeriod_s + 1e-9));
  // the ramp: v0 / a_em, within watchdog_stop_s
  EXPECT_WITHIN(t_zero - t_trip, v0 / lim.emergency_decel_mps2, absolute(2 * kPeriod_s));
  EXPECT_LE(t_zero - t_trip, lim.watchdog_stop_s + kPeriod_s);
  // no host command reached the runtime after the loss, and none was needed
  for (std::size_t k = k_loss; k < r.periods.size(); ++k) ASSERT_FALSE(r.periods[k].command_sent);

  // the chair at rest (below 0.02 m/s for good) within 0.6 s of the setpoint
  double t_rest = r.rows.front().t_s;
  for (const run::Row& row : r.rows) {
    if (std::abs(row.eta.x()) >= 0.02) t_rest = row.t_s;
  }
  EXPECT_LE(t_rest, t_zero + 0.6);
  // the travel against the independent computation; the tolerance is the chair's tracking
  // lag behind the runtime's ramped reference (0.05 m on the flat; downhill gravity adds to
  // it: 0.1 m)
  const double predicted = v0 * (t_trip - t_loss) + v0 * v0 / (2.0 * lim.emergency_decel_mps2);
  const double measured = stopping_distance_from(r.rows, t_loss);
  std::printf(
      "%s: v0 %.4f m/s, trip after %.3f s, ramp %.3f s, at rest %.3f s after the loss, "
      "travel %.4f m (predicted %.4f)\n",
      file, v0, t_trip - t_loss, t_zero - t_trip, t_rest - t_loss, measured, predicted);
  EXPECT_WITHIN(measured, predicted, absolute(tolerance_m));
}

TEST(FaultScenarios, CommandLossOnTheFlatStopsAsTheWatchdogPredicts) {
  check_command_loss("command_loss_flat.yaml", 0.05);
}

TEST(FaultScenarios, CommandLossDownASixDegreeSlopeStopsAsTheWatchdogPredicts) {
  check_command_loss("command_loss_slope6.yaml", 0.1);
}

TEST(FaultScenarios, EstopWhileTurningCutsTheDriveWithinOnePeriod) {
  const scenario::Scenario s = scenario::load_scenario(fault_scenario("estop_while_turning.yaml"));
  const ObservedRun r = run_observed(s);
  ASSERT_FALSE(r.twin.diverged || r.twin.tipped || r.twin.aborted) << r.twin.cause;
  const std::size_t k_press = period_at(r, s.faults.at(0).start_s);
  ASSERT_LT(k_press + 1, r.periods.size());
  EXPECT_TRUE(r.periods[k_press].estop);
  EXPECT_FALSE(r.periods[k_press - 1].estop);
  // turning at the press: both PWMs away from stop just before
  EXPECT_GT(std::abs(r.periods[k_press - 1].actuation.pwm[0] - runtime::kPwmStop), 1.0);
  EXPECT_TRUE(r.periods[k_press - 1].actuation.drive_enable);
  // the press period itself writes PWM stop with the drive off, and so does every later one
  for (std::size_t k = k_press; k < r.periods.size(); ++k) {
    ASSERT_EQ(r.periods[k].actuation.pwm[0], runtime::kPwmStop) << k;
    ASSERT_EQ(r.periods[k].actuation.pwm[1], runtime::kPwmStop) << k;
    ASSERT_FALSE(r.periods[k].actuation.drive_enable) << k;
  }
  std::printf("estop: speed at the press %.3f m/s, 1 s later %.4f m/s, at the end %.4f m/s\n",
              speed_at(r, 3.0), speed_at(r, 4.0), r.rows.back().eta.x());
  // with the drive off the parking brakes hold the wheels: the chair comes to rest
  EXPECT_LT(std::abs(speed_at(r, s.faults.at(0).start_s + 1.0)), 0.01);
  EXPECT_LT(std::abs(r.rows.back().eta.x()), 0.01);
}

TEST(FaultScenarios, AnAppearingObstacleStopsTheChairBeforeContact) {
  const scenario::Scenario s = scenario::load_scenario(fault_scenario("obstacle_appearing.yaml"));
  const double appear_s = s.road.obstacles.at(0).appear_s;
  const ObservedRun r = run_observed(s);
  ASSERT_FALSE(r.twin.diverged || r.twin.tipped || r.twin.aborted) << r.twin.cause;
  // absent before appear_s: no obstacle stop while nothing is in range
  const std::size_t k_appear = period_at(r, appear_s);
  for (std::size_t k = 0; k < k_appear; ++k)
    ASSERT_FALSE(r.periods[k].safety.faults & runtime::kFaultObstacle) << k;
  std::size_t k_stop = k_appear;
  while (k_stop < r.periods.size() && !(r.periods[k_stop].safety.faults & runtime::kFaultObstacle))
    ++k_stop;
  ASSERT_LT(k_stop, r.periods.size()) << "the obstacle stop never engaged";
  EXPECT_EQ(r.obstacle_contacts, 0u);
  EXPECT_LT(std::abs(r.rows.back().eta.x()), 0.01);
  const double face_x = s.road.obstacles[0].x_m - 0.5 * s.road.obstacles[0].size_x_m;
  std::printf("obstacle: stop engaged at %.3f s, chair P at rest at x %.3f m (box face %.3f m)\n",
              r.periods[k_stop].t_s, r.rows.back().pose_P.x(), face_x);
}

TEST(FaultScenarios, OverTemperatureLatchesTheDriveOff) {
  const scenario::Scenario s =
      scenario::load_scenario(fault_scenario("over_temperature_stall.yaml"));
  const ObservedRun r = run_observed(s);
  ASSERT_FALSE(r.twin.diverged || r.twin.tipped || r.twin.aborted) << r.twin.cause;
  std::size_t k_trip = 0;
  while (k_trip < r.periods.size() && !r.periods[k_trip].latched) ++k_trip;
  ASSERT_LT(k_trip, r.periods.size())
      << "no trip; hottest motor " << r.periods.back().motor_temp_C.maxCoeff() << " deg C";
  // it trips at the threshold, and nothing after un-latches it or powers the drive
  EXPECT_GE(r.periods[k_trip].motor_temp_C.maxCoeff(), r.limits.over_temperature_C - 0.5);
  if (k_trip > 0) {
    EXPECT_LT(r.periods[k_trip - 1].motor_temp_C.maxCoeff(), r.limits.over_temperature_C + 0.5);
  }
  for (std::size_t k = k_trip; k < r.periods.size(); ++k) {
    ASSERT_TRUE(r.periods[k].latched) << k;
    ASSERT_FALSE(r.periods[k].actuation.drive_enable) << k;
  }
  std::printf("over-temperature: tripped at %.2f s at %.2f deg C; chair at x %.3f m\n",
              r.periods[k_trip].t_s, r.periods[k_trip].motor_temp_C.maxCoeff(),
              r.rows.back().pose_P.x());
}

// the largest distance of the chair's centre of mass from the reference's path (every point
// the reference passes in the run) from t_from_s on [m]: leaving the path, not falling behind
double largest_path_error_m(const ObservedRun& r, double t_from_s) {
  double worst = 0.0;
  for (const run::Row& row : r.rows) {
    if (row.t_s < t_from_s) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (const run::Row& ref : r.rows)
      nearest = std::min(nearest, (row.pose_C - ref.ref_C).head<2>().norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

// every encoder and AHRS fault kind: never past the speed limit. A fault the runtime's
// plausibility checks catch latches the drive off from the fault onset on, never before,
// and the chair comes to rest; garbage must be caught. A fault they cannot see (some stuck,
// wrong, slow or delayed values) must not make the chair run away: it stays within 0.3 m of
// the reference's path (falling behind on it is no unintended motion). Non-finite readings
// (off, intermittent) stop the chair in their periods and the commanded speeds resume from
// where it stopped, so stop-and-go in a turn moves its circle: within 1 m of the path. The
// outcome of each kind is printed.
void check_sensor_sweep(const char* file) {
  const std::vector<batch::RunSpec> runs = batch::expand_file(fault_scenario(file));
  ASSERT_EQ(runs.size(), 7u);
  for (const batch::RunSpec& spec : runs) {
    const scenario::Scenario& s = spec.scenario;
    const ObservedRun r = run_observed(s);
    ASSERT_FALSE(r.twin.diverged || r.twin.tipped || r.twin.aborted) << r.twin.cause;
    const scenario::FaultSpec& f = s.faults.at(0);
    double v_max = 0.0, err_during = 0.0, err_final = r.rows.back().pos_err_m;
    for (const run::Row& row : r.rows) {
      v_max = std::max(v_max, std::abs(row.eta.x()));
      if (f.active(row.t_s)) err_during = std::max(err_during, row.pos_err_m);
    }
    std::size_t k_latch = 0;
    while (k_latch < r.periods.size() &&
           !(r.periods[k_latch].safety.faults & runtime::kFaultSensor))
      ++k_latch;
    const bool caught = k_latch < r.periods.size();
    EXPECT_LE(v_max, r.limits.speed_limit_mps + 0.05) << f.kind;
    if (caught) {
      EXPECT_GE(r.periods[k_latch].t_s, f.start_s - 1e-9) << f.kind << ": caught before the fault";
      for (std::size_t k = k_latch; k < r.periods.size(); ++k) {
        ASSERT_FALSE(r.periods[k].actuation.drive_enable) << f.kind << " " << k;
      }
      EXPECT_LT(std::abs(r.rows.back().eta.x()), 0.01) << f.kind;
      const double travel_m = (r.rows.back().pose_P - row_at(r, f.start_s).pose_P).head<2>().norm();
      std::printf("%s %-12s: caught %.3f s after onset, max speed %.3f m/s, at rest %.3f m on\n",
                  f.target.c_str(), f.kind.c_str(), r.periods[k_latch].t_s - f.start_s, v_max,
                  travel_m);
    } else {
      EXPECT_NE(f.kind, "garbage") << "garbage readings must be caught";
      const double off_path = largest_path_error_m(r, f.start_s);
      const bool stop_and_go = f.kind == "off" || f.kind == "intermittent";
      EXPECT_LT(off_path, stop_and_go ? 1.0 : 0.3) << f.kind;
      std::printf(
          "%s %-12s: not caught, max speed %.3f m/s, position error during %.3f m, "
          "final %.3f m, off the path at most %.3f m\n",
          f.target.c_str(), f.kind.c_str(), v_max, err_during, err_final, off_path);
    }
  }
}

TEST(FaultScenarios, EveryFaultScenarioFileIsValid) {
  // sweeps and Monte Carlo studies expand as wheeltwin batch does; each run has faults
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(fault_scenario(""))) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    EXPECT_NO_THROW({
      for (const batch::RunSpec& spec : batch::expand_file(e.path()))
        EXPECT_TRUE(!spec.scenario.faults.empty() || !spec.scenario.road.obstacles.empty());
    }) << e.path();
  }
  EXPECT_EQ(files, 8);
}

TEST(FaultScenarios, EncoderFaultsOfEveryKindCauseNoRunaway) {
  check_sensor_sweep("encoder_faults.yaml");
}

TEST(FaultScenarios, AhrsFaultsOfEveryKindCauseNoRunaway) {
  check_sensor_sweep("ahrs_faults.yaml");
}

TEST(FaultScenarios, AhrsFaultsOfEveryKindWhileTurningCauseNoRunaway) {
  check_sensor_sweep("ahrs_faults_turning.yaml");
}

}  // namespace
}  // namespace wheeltwin::faults::test
