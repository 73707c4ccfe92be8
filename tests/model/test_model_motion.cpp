// Open-loop behaviour of the wheelchair model: symmetry, rest, caster trailing, and the
// forward acceleration of the dissertation's no-slip model.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "platform_from_model.hpp"
#include "wheelchair_model.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::model_test {
namespace {

using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

class WheelchairMotion : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    model_ = load_wheelchair(error);
    ASSERT_NE(model_, nullptr) << wheelchair_path() << ": " << error;
    data_.reset(mj_makeData(model_.get()));
    m = model_.get();
    d = data_.get();
    motor_r_ = id_of(m, mjOBJ_ACTUATOR, "motor_right");
    motor_l_ = id_of(m, mjOBJ_ACTUATOR, "motor_left");
  }

  // steps for duration_s with constant wheel torques [N m]
  void drive(double duration_s, double torque_right_Nm, double torque_left_Nm) {
    const int steps = static_cast<int>(std::lround(duration_s / m->opt.timestep));
    for (int k = 0; k < steps; ++k) {
      d->ctrl[motor_r_] = torque_right_Nm;
      d->ctrl[motor_l_] = torque_left_Nm;
      mj_step(m, d);
    }
  }

  ModelPtr model_;
  DataPtr data_;
  const mjModel* m = nullptr;
  mjData* d = nullptr;
  int motor_r_ = -1;
  int motor_l_ = -1;
};

TEST_F(WheelchairMotion, SymmetricTorquesDriveStraight) {
  const double yaw0 = chassis_yaw_rad(m, d);
  drive(5.0, 10.0, 10.0);
  const int root = qpos_of(m, "root");
  // it went somewhere (about 7 m), without turning or drifting sideways
  EXPECT_GT(d->qpos[root], 5.0);
  EXPECT_WITHIN(chassis_yaw_rad(m, d) - yaw0, 0.0, absolute(1e-6));
  EXPECT_WITHIN(d->qpos[root + 1], 0.0, absolute(1e-6));
  EXPECT_EQ(d->warning[mjWARN_BADQACC].number, 0);
}

TEST_F(WheelchairMotion, PositiveEncoderAnglesMeanRollingForward) {
  const int root = qpos_of(m, "root");
  const double x0 = d->qpos[root];
  drive(2.0, 10.0, 10.0);
  const double r = platform_from_model(m).r_m;
  const double travelled_m = d->qpos[root] - x0;
  ASSERT_GT(travelled_m, 0.5);
  // arc length rolled by each wheel equals the distance (no slip at 10 N m), within the
  // few millimetres of tyre sink and settling
  const double right = d->sensordata[sensor_adr(m, "enc_right_pos")];
  const double left = d->sensordata[sensor_adr(m, "enc_left_pos")];
  EXPECT_WITHIN(r * right, travelled_m, relative(0.01));
  EXPECT_WITHIN(r * left, travelled_m, relative(0.01));
  EXPECT_GT(d->sensordata[sensor_adr(m, "enc_right_vel")], 0.0);
  EXPECT_GT(d->sensordata[sensor_adr(m, "enc_left_vel")], 0.0);
}

TEST_F(WheelchairMotion, StaysAtRestWithZeroTorque) {
  // 0.5 s to settle into the contacts, then 10 s at rest
  drive(0.5, 0.0, 0.0);
  const int root = qpos_of(m, "root");
  const double x0 = d->qpos[root];
  const double y0 = d->qpos[root + 1];
  const double yaw0 = chassis_yaw_rad(m, d);
  drive(10.0, 0.0, 0.0);
  EXPECT_LT(std::hypot(d->qpos[root] - x0, d->qpos[root + 1] - y0), 1e-3);
  EXPECT_WITHIN(chassis_yaw_rad(m, d) - yaw0, 0.0, absolute(1e-6));
}

TEST_F(WheelchairMotion, CastersTurnedSidewaysSwivelToTrail) {
  // both casters turned 90 deg outwards, then 2 s at 10 N m and 2 s coasting (about 3 m)
  const int right = qpos_of(m, "caster_right_swivel");
  const int left = qpos_of(m, "caster_left_swivel");
  d->qpos[right] = 0.5 * std::numbers::pi;
  d->qpos[left] = -0.5 * std::numbers::pi;
  drive(2.0, 10.0, 10.0);
  drive(2.0, 0.0, 0.0);
  EXPECT_GT(d->qpos[qpos_of(m, "root")], 2.0);
  const double ten_deg = 10.0 * std::numbers::pi / 180.0;
  EXPECT_WITHIN(wrap_angle_rad(d->qpos[right]), 0.0, absolute(ten_deg));
  EXPECT_WITHIN(wrap_angle_rad(d->qpos[left]), 0.0, absolute(ten_deg));
}

TEST_F(WheelchairMotion, CastersFlipToTrailWhenReversingUnderWheelSpeedControl) {
  // reversing under equal torques is yaw-unstable (the -(m - 2 m_w) d w v term), so hold
  // each wheel at -0.5 m/s with a proportional speed loop, as the chair's drive would
  const int right = qpos_of(m, "caster_right_swivel");
  const int left = qpos_of(m, "caster_left_swivel");
  d->qpos[right] = 0.3;
  d->qpos[left] = 0.3;
  const int wr = qvel_of(m, "wheel_right_joint");
  const int wl = qvel_of(m, "wheel_left_joint");
  const double r = platform_from_model(m).r_m;
  const double target_radps = -0.5 / r;
  const double gain_Nms = 40.0;
  const double limit_Nm = m->actuator_ctrlrange[2 * motor_r_ + 1];
  const double yaw0 = chassis_yaw_rad(m, d);
  for (int k = 0; k < 4000; ++k) {
    d->ctrl[motor_r_] = std::clamp(gain_Nms * (target_radps - d->qvel[wr]), -limit_Nm, limit_Nm);
    d->ctrl[motor_l_] = std::clamp(gain_Nms * (target_radps - d->qvel[wl]), -limit_Nm, limit_Nm);
    mj_step(m, d);
  }
  EXPECT_LT(d->qpos[qpos_of(m, "root")], -1.5);
  const double ten_deg = 10.0 * std::numbers::pi / 180.0;
  EXPECT_WITHIN(std::abs(wrap_angle_rad(d->qpos[right])), std::numbers::pi, absolute(ten_deg));
  EXPECT_WITHIN(std::abs(wrap_angle_rad(d->qpos[left])), std::numbers::pi, absolute(ten_deg));
  EXPECT_WITHIN(chassis_yaw_rad(m, d) - yaw0, 0.0, absolute(0.1));
}

TEST_F(WheelchairMotion, EnergyDoesNotGrowInAPassiveCoast) {
  // a turning start with one caster off its trail, then 5 s without torque
  d->qpos[qpos_of(m, "caster_right_swivel")] = 1.0;
  drive(2.0, 10.0, 6.0);
  const auto energy_J = [this] {
    mj_forward(m, d);
    std::array<mjtNum, 64> Mv{};
    mj_mulM(m, d, Mv.data(), d->qvel);
    double e = 0.5 * mju_dot(Mv.data(), d->qvel, m->nv);
    for (int b = 1; b < m->nbody; ++b)
      e -= m->body_mass[b] * m->opt.gravity[2] * d->xipos[3 * b + 2];
    return e;
  };
  ASSERT_LE(m->nv, 64);
  double previous_J = energy_J();
  const double start_J = previous_J;
  double largest_rise_J = 0.0;
  for (int k = 0; k < 5000; ++k) {
    d->ctrl[motor_r_] = 0.0;
    d->ctrl[motor_l_] = 0.0;
    mj_step(m, d);
    const double e = energy_J();
    largest_rise_J = std::max(largest_rise_J, e - previous_J);
    previous_J = e;
  }
  // no step adds energy (beyond round-off), and damping takes some out
  EXPECT_WITHIN(largest_rise_J, 0.0, absolute(1e-6));
  EXPECT_LT(previous_J, start_J - 1.0);
}

TEST_F(WheelchairMotion, ForwardAccelerationMatchesTheNoSlipModel) {
  // dissertation eq. 3.13: (m + 2 I_w / r^2) v_dot = (tau_r + tau_l) / r; the casters'
  // rolling inertia and the bearing damping are not in it (about 1 % together)
  const PlatformFromModel p = platform_from_model(m);
  const double torque_Nm = 10.0;
  const double expected_mps2 =
      2.0 * torque_Nm / p.r_m / (p.m_kg + 2.0 * p.I_w_kgm2 / (p.r_m * p.r_m));
  const int root = qvel_of(m, "root");
  drive(0.5, torque_Nm, torque_Nm);
  const double v0 = d->qvel[root];
  drive(1.0, torque_Nm, torque_Nm);
  EXPECT_WITHIN(d->qvel[root] - v0, expected_mps2 * 1.0, relative(0.02));
}

TEST_F(WheelchairMotion, YawAccelerationMatchesTheNoSlipModel) {
  // casters set tangent to their circles about P, then opposite torques: eq. 3.13 gives
  // Mbar_22 w_dot = R (tau_r - tau_l) / r with Mbar_22 = I + (m - 4 m_w) d^2 + 2 (R/r)^2 I_w;
  // the casters' rolling inertia is added here; the remaining 2 % (most likely caster swivel
  // and scrub) is not modelled
  const PlatformFromModel p = platform_from_model(m);
  double caster_rolling_kgm2 = 0.0;
  for (const char* side : {"right", "left"}) {
    const std::string fork = std::string("caster_") + side + "_fork";
    const std::string wheel = std::string("caster_") + side + "_wheel";
    const std::string swivel = std::string("caster_") + side + "_swivel";
    const std::string tyre = std::string("caster_") + side + "_collision";
    const int f = id_of(m, mjOBJ_BODY, fork.c_str());
    const int w = id_of(m, mjOBJ_BODY, wheel.c_str());
    // swivel head position relative to P: trailing for a yaw about P points the wheel along
    // the head's velocity w x p, i.e. at atan2(p_x, -p_y)
    const double* head = m->body_pos + 3 * f;
    d->qpos[qpos_of(m, swivel.c_str())] = std::atan2(head[0], -head[1]);
    mj_kinematics(m, d);
    const double rho_x = d->xpos[3 * w] - d->xpos[3 * id_of(m, mjOBJ_BODY, "chassis")];
    const double rho_y = d->xpos[3 * w + 1] - d->xpos[3 * id_of(m, mjOBJ_BODY, "chassis") + 1];
    const double rc = m->geom_size[3 * id_of(m, mjOBJ_GEOM, tyre.c_str())];
    caster_rolling_kgm2 += m->body_inertia[3 * w + 1] * (rho_x * rho_x + rho_y * rho_y) / (rc * rc);
  }
  const double Mbar22 = p.I_kgm2 + (p.m_kg - 4.0 * p.m_w_kg) * p.d_m * p.d_m +
                        2.0 * (p.R_m / p.r_m) * (p.R_m / p.r_m) * p.I_w_kgm2 + caster_rolling_kgm2;
  const double torque_Nm = 5.0;
  const double expected_radps2 = p.R_m * 2.0 * torque_Nm / p.r_m / Mbar22;
  const int yaw_dof = qvel_of(m, "root") + 5;
  drive(0.2, torque_Nm, -torque_Nm);
  const double w0 = d->qvel[yaw_dof];
  drive(0.3, torque_Nm, -torque_Nm);
  EXPECT_WITHIN((d->qvel[yaw_dof] - w0) / 0.3, expected_radps2, relative(0.03));
}

// the anti-tip rollers: 80 N m per wheel (beyond the ~62 N m at which the front lifts for
// good; the motors' 60 N m range is widened for the test) pitches the chair back until the rollers
// touch; the catch angle follows from their geometry (centre 0.36 m behind and 0.09 m below the
// axle, radius 0.035 m, axle 0.17 m up: 0.09 cos(phi) + 0.36 sin(phi) = 0.135, phi = 7.3 deg);
// without them the chair goes over
double max_pitch_under_a_torque_step_deg(const mjModel* m, mjData* d, int motor_r, int motor_l) {
  const int chassis = id_of(m, mjOBJ_BODY, "chassis");
  double max_pitch = 0.0;
  const int steps = static_cast<int>(std::lround(1.5 / m->opt.timestep));
  for (int k = 0; k < steps; ++k) {
    d->ctrl[motor_r] = 80.0;
    d->ctrl[motor_l] = 80.0;
    mj_step(m, d);
    // nose-up pitch: the chassis x axis rising out of the floor plane
    const double pitch = std::asin(std::clamp(d->xmat[9 * chassis + 6], -1.0, 1.0));
    max_pitch = std::max(max_pitch, pitch * 180.0 / std::numbers::pi);
  }
  return max_pitch;
}

TEST_F(WheelchairMotion, AntiTipRollersCatchABackwardPitchAtTheirGeometricAngle) {
  mjModel* wide = model_.get();
  for (int a : {motor_r_, motor_l_}) {
    wide->actuator_ctrlrange[2 * a] = -100.0;
    wide->actuator_ctrlrange[2 * a + 1] = 100.0;
  }
  drive(1.0, 0.0, 0.0);
  const double caught_deg = max_pitch_under_a_torque_step_deg(m, d, motor_r_, motor_l_);
  std::printf("anti-tip rollers: largest pitch %.2f deg under 80 N m per wheel\n", caught_deg);
  // the catch angle, plus the overshoot of the soft contact while the rollers load up
  EXPECT_WITHIN(caught_deg, 7.3, absolute(0.5));
  EXPECT_EQ(d->warning[mjWARN_BADQACC].number, 0);

  // the same without the rollers' collision: over backwards
  mjModel* bare = wide;
  for (const char* g : {"anti_tip_right_collision", "anti_tip_left_collision"}) {
    bare->geom_contype[id_of(bare, mjOBJ_GEOM, g)] = 0;
    bare->geom_conaffinity[id_of(bare, mjOBJ_GEOM, g)] = 0;
  }
  mj_resetData(bare, d);
  drive(1.0, 0.0, 0.0);
  EXPECT_GT(max_pitch_under_a_torque_step_deg(bare, d, motor_r_, motor_l_), 45.0);
}

}  // namespace
}  // namespace wheeltwin::model_test
