// Properties every dynamic law of issue 4 must have: registered, rejects bad gains, brakes
// on non-finite input, allocates nothing per step.
#include <gtest/gtest.h>

#include <limits>
#include <string_view>

#include "test_backstepping_cases.hpp"
#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"

using namespace wheeltwin::testing;
namespace ctl = wheeltwin::control;

namespace {

constexpr const char* kDynamicLaws[] = {"backstepping", "backstepping_robust", "backstepping_slip",
                                        "sliding_mode", "sliding_mode_robust"};

ctl::LoopConfig oracle_config() {
  ctl::LoopConfig cfg;
  cfg.platform = ctl::models::example_platform();
  cfg.torque_limit_Nm = 1000.0;
  cfg.state_source = ctl::StateSource::kOracle;
  return cfg;
}

}  // namespace

TEST(DynamicLaws, AreAllRegistered) {
  for (const char* law : kDynamicLaws) {
    bool found = false;
    for (const char* n : ctl::law_names()) found = found || std::string_view(n) == law;
    EXPECT_TRUE(found) << law;
    const auto made = ctl::make_law(law);
    ASSERT_NE(made, nullptr) << law;
    EXPECT_EQ(std::string_view(made->name()), law);
  }
}

TEST(DynamicLaws, RejectOutOfRangeGains) {
  for (const char* law : kDynamicLaws) {
    ctl::GainSet g;
    g.set("k_y", -1.0);
    ctl::ControlLoop loop;
    EXPECT_EQ(loop.configure(oracle_config(), law, g), ctl::Status::kInvalidParameter) << law;
  }
}

TEST(DynamicLaws, NonFiniteInputGivesZeroTorqueAndAnError) {
  for (const char* law : kDynamicLaws) {
    ctl::ControlLoop loop;
    ASSERT_EQ(loop.configure(oracle_config(), law, ctl::GainSet{}), ctl::Status::kOk) << law;
    ctl::models::PlantOptions opt;
    opt.kind = ctl::models::PlantKind::kSlip;
    ctl::models::PlantSimulator plant(oracle_config().platform, opt);
    plant.reset({3.0, 0.0, M_PI});
    ASSERT_EQ(loop.reset({3.0, 0.0, M_PI}, 0.0), ctl::Status::kOk);
    const auto ref = t51_reference();
    ctl::models::run_closed_loop(loop, ref, plant, 0.5);
    ctl::Measurements m = plant.measurements();
    m.t_s += 0.005;
    m.wheel_speed_radps.x() = std::numeric_limits<double>::quiet_NaN();
    ctl::Oracle o = plant.oracle();
    const ctl::Command bad = loop.step(m, &o, ref.at(m.t_s));
    EXPECT_EQ(bad.status, ctl::Status::kNonFiniteInput) << law;
    EXPECT_EQ(bad.torque_Nm, Eigen::Vector2d::Zero()) << law;
    m = plant.measurements();
    m.t_s += 0.010;
    o.bristle_m.y() = std::numeric_limits<double>::infinity();
    const ctl::Command bad_oracle = loop.step(m, &o, ref.at(m.t_s));
    EXPECT_EQ(bad_oracle.status, ctl::Status::kNonFiniteInput) << law;
    EXPECT_EQ(bad_oracle.torque_Nm, Eigen::Vector2d::Zero()) << law;
  }
}

TEST(DynamicLaws, StepAllocatesNothingAfterWarmUp) {
  for (const char* law : kDynamicLaws) {
    ctl::ControlLoop loop;
    ASSERT_EQ(loop.configure(oracle_config(), law, ctl::GainSet{}), ctl::Status::kOk) << law;
    ctl::models::PlantOptions opt;
    opt.kind = ctl::models::PlantKind::kSlip;
    opt.theta = {2.0, 2.0};
    ctl::models::PlantSimulator plant(oracle_config().platform, opt);
    plant.reset({3.0, 0.0, M_PI});
    ASSERT_EQ(loop.reset({3.0, 0.0, M_PI}, 0.0), ctl::Status::kOk);
    const auto ref = t51_reference();
    // warm-up, then count only the loop's step
    ctl::models::run_closed_loop(loop, ref, plant, 0.1);
    std::uint64_t allocations = 0;
    for (int k = 0; k < 200; ++k) {
      const ctl::Measurements m = plant.measurements();
      const ctl::Oracle o = plant.oracle();
      const ctl::Reference r = ref.at(m.t_s);
      ctl::Command cmd;
      {
        const AllocationCounter counter;
        cmd = loop.step(m, &o, r);
        allocations += counter.count();
      }
      ASSERT_TRUE(ctl::is_usable(cmd.status))
          << law << " " << ctl::to_string(cmd.status) << " k " << k;
      plant.advance(cmd.torque_Nm, 0.005);
    }
    EXPECT_EQ(allocations, 0u) << law;
  }
}
