#include <gtest/gtest.h>

#include <cmath>

#include "wheeltwin/runtime/motor_model.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::runtime {
namespace {

using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

TEST(MotorModel, ZeroTorqueAtRestIsPwmStop) {
  EXPECT_WITHIN(pwm_for_torque(MotorParams{}, 0.0, 0.0), 50.0, absolute(1e-12));
}

TEST(MotorModel, ForwardTorqueIsBelowFiftyBackwardAbove) {
  const MotorParams m;
  EXPECT_LT(pwm_for_torque(m, 10.0, 0.0), 50.0);
  EXPECT_GT(pwm_for_torque(m, -10.0, 0.0), 50.0);
}

TEST(MotorModel, VoltageIsCurrentTimesResistancePlusBackEmf) {
  // independent computation: u = (tau / k_t) R + k_e w, duty = u / V, pwm = 50 (1 - duty)
  const MotorParams m;
  const double tau = 12.0, w = 3.0;
  const double u = tau / m.torque_constant_NmpA * m.resistance_ohm + m.back_emf_Vsprad * w;
  EXPECT_WITHIN(pwm_for_torque(m, tau, w), 50.0 * (1.0 - u / m.supply_V), absolute(1e-12));
}

TEST(MotorModel, TorqueOfPwmInvertsPwmOfTorqueWithinCurrentLimit) {
  const MotorParams m;
  for (double tau : {-40.0, -5.0, 0.0, 7.5, 50.0}) {
    for (double w : {-4.0, 0.0, 2.0, 6.0}) {
      EXPECT_WITHIN(torque_for_pwm(m, pwm_for_torque(m, tau, w), w), tau, absolute(1e-9));
    }
  }
}

TEST(MotorModel, CurrentLimitCapsTorque) {
  const MotorParams m;
  const double tau_max = m.torque_constant_NmpA * m.current_limit_A;
  EXPECT_WITHIN(torque_for_pwm(m, pwm_for_torque(m, 10.0 * tau_max, 0.0), 0.0), tau_max,
                relative(1e-12));
  EXPECT_WITHIN(torque_for_pwm(m, 0.0, 0.0), tau_max, relative(1e-12));
}

TEST(MotorModel, PwmStaysInRangeAndNonFiniteInputsStop) {
  const MotorParams m;
  EXPECT_WITHIN(pwm_for_torque(m, 1e9, 100.0), 0.0, absolute(1e-12));
  EXPECT_WITHIN(pwm_for_torque(m, -1e9, -100.0), 100.0, absolute(1e-12));
  EXPECT_EQ(pwm_for_torque(m, std::nan(""), 0.0), kPwmStop);
  EXPECT_EQ(pwm_for_torque(m, 1.0, INFINITY), kPwmStop);
}

}  // namespace
}  // namespace wheeltwin::runtime
