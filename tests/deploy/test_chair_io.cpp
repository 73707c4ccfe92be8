// The twin as the chair's I/O: sensors and local inputs out, PWM in through the runtime's
// DC motor model, motors heating through the runtime's thermal model.
#include <gtest/gtest.h>

#include "deploy_fixture.hpp"
#include "wheeltwin/contact/contact_factory.hpp"
#include "wheeltwin/deploy/chair_io.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::deploy {
namespace {

using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

struct IoRig {
  IoRig()
      : s(testing::straight_scenario("sil", 1.0)),
        plant(run::load_plant(s)),
        sim(plant, contact::make_contact_model(s.road, plant), sim::PhysicsSettings{}),
        io(sim, ChairIoParams{}) {
    EXPECT_TRUE(sim.reset(0.0, 0.0, 0.0).ok);
  }
  scenario::Scenario s;
  model::ChairModel plant;
  sim::Simulation sim;
  ChairIo io;
};

TEST(ChairIo, PwmFromTheRuntimesTorqueGivesThatTorqueBackAtTheWheelSpeed) {
  IoRig rig;
  const runtime::MotorParams motor{};
  // drive a little so that the wheels turn and back-EMF matters
  rig.sim.data()->qvel[rig.plant.ids.wheel_dof[0]] = 2.0;
  rig.sim.data()->qvel[rig.plant.ids.wheel_dof[1]] = -1.0;
  runtime::Actuation a;
  a.drive_enable = true;
  a.pwm << runtime::pwm_for_torque(motor, 20.0, 2.0), runtime::pwm_for_torque(motor, -10.0, -1.0);
  rig.io.apply(a);
  const Eigen::Vector2d tau = rig.io.begin_step();
  EXPECT_WITHIN(tau.x(), 20.0, relative(1e-9));
  EXPECT_WITHIN(tau.y(), -10.0, relative(1e-9));
  // the same PWM at a higher speed: back-EMF lowers the current by k_e dw / R
  rig.sim.data()->qvel[rig.plant.ids.wheel_dof[0]] = 3.0;
  const double expected =
      20.0 - motor.torque_constant_NmpA * motor.back_emf_Vsprad * 1.0 / motor.resistance_ohm;
  EXPECT_WITHIN(rig.io.begin_step().x(), expected, relative(1e-9));
}

TEST(ChairIo, DrivePowerOffGivesNoMotorCurrentAndTheParkingBrakesHold) {
  IoRig rig;
  const BrakeParams b{};
  mjData* d = rig.sim.data();
  const int dof_r = rig.plant.ids.wheel_dof[0], dof_l = rig.plant.ids.wheel_dof[1];
  const int q_r = rig.plant.ids.wheel_qpos[0];
  runtime::Actuation a;
  a.drive_enable = false;
  a.pwm << 0.0, 100.0;
  rig.io.apply(a);
  // engaging at rest: no torque, no current, no heating, whatever the PWM
  d->qvel[dof_r] = d->qvel[dof_l] = 0.0;
  EXPECT_EQ(rig.io.begin_step(), Eigen::Vector2d::Zero());
  EXPECT_EQ(rig.io.current_A(), Eigen::Vector2d::Zero());
  rig.io.end_step(1.0);
  EXPECT_WITHIN(rig.io.thermal().temperature_C().x(), 25.0, absolute(0.0));
  // pushed 5 mrad on at 0.1 rad/s: spring and damper oppose it
  d->qpos[q_r] += 0.005;
  d->qvel[dof_r] = 0.1;
  EXPECT_WITHIN(rig.io.begin_step().x(),
                -b.stiffness_Nm_per_rad * 0.005 - b.damping_Nms_per_rad * 0.1, relative(1e-12));
  // forced far past the holding torque: the brake slips at it, opposing the motion
  d->qpos[q_r] += 1.0;
  d->qvel[dof_r] = 5.0;
  EXPECT_WITHIN(rig.io.begin_step().x(), -b.holding_torque_Nm, relative(1e-12));
}

TEST(ChairIo, CopperLossesHeatTheMotorsTowardsAmbientPlusGainTimesLoss) {
  IoRig rig;
  runtime::Actuation a;
  a.drive_enable = true;
  a.pwm << 0.0, 0.0;  // full forward at rest: the current at the driver's limit
  rig.io.apply(a);
  rig.io.set_thermal_gain_scale(2.0);
  rig.io.begin_step();
  const double i = rig.io.current_A().x();
  EXPECT_WITHIN(i, runtime::MotorParams{}.current_limit_A, relative(1e-12));
  const runtime::MotorThermalParams th{};
  const double h = 0.1;
  rig.io.end_step(h);
  // one explicit-Euler step of T' = (ambient + 2 gain i^2 R - T) / tau from ambient
  const double rise = h * 2.0 * th.thermal_gain_CpW * i * i * 0.3 / th.thermal_tau_s;
  EXPECT_WITHIN(rig.io.thermal().temperature_C().x(), th.ambient_C + rise, relative(1e-12));
}

TEST(ChairIo, SampleIsTheChairAtRestInAutomaticModeWithItsRangefinders) {
  IoRig rig;
  runtime::SensorSample s;
  rig.io.read(0.25, &s);
  EXPECT_WITHIN(s.meas.t_s, 0.25, absolute(0.0));
  EXPECT_TRUE(s.safety.automatic);
  EXPECT_FALSE(s.safety.estop);
  EXPECT_FALSE(s.safety.local_reset);
  EXPECT_EQ(s.safety.joystick, Eigen::Vector2d::Zero());
  EXPECT_EQ(s.safety.range_m, s.meas.range_m);
  // an empty floor: every ray misses and reads the 6 m maximum
  EXPECT_WITHIN(s.meas.range_m.minCoeff(), 6.0, absolute(0.0));
  EXPECT_WITHIN(s.safety.motor_temp_C.x(), 25.0, absolute(0.0));
}

}  // namespace
}  // namespace wheeltwin::deploy
