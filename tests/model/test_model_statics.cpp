// The wheelchair standing still: wheel loads, centre of mass, IMU and rangefinders.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "platform_from_model.hpp"
#include "wheelchair_model.hpp"
#include "wheeltwin/control/models/slip_model.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::model_test {
namespace {

using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

constexpr double kGravity_mps2 = 9.81;

class WheelchairStanding : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    model_ = load_wheelchair(error);
    ASSERT_NE(model_, nullptr) << wheelchair_path() << ": " << error;
    data_.reset(mj_makeData(model_.get()));
    m = model_.get();
    d = data_.get();
  }

  // lets the chair settle on its wheels for 1 s with zero torque
  void settle() {
    for (int k = 0; k < 1000; ++k) mj_step(m, d);
  }

  ModelPtr model_;
  DataPtr data_;
  const mjModel* m = nullptr;
  mjData* d = nullptr;
};

TEST_F(WheelchairStanding, OnlyTheFourWheelsTouchTheFloor) {
  settle();
  const int floor = id_of(m, mjOBJ_GEOM, "floor");
  const std::array<int, 4> wheels = {id_of(m, mjOBJ_GEOM, "wheel_right_collision"),
                                     id_of(m, mjOBJ_GEOM, "wheel_left_collision"),
                                     id_of(m, mjOBJ_GEOM, "caster_right_collision"),
                                     id_of(m, mjOBJ_GEOM, "caster_left_collision")};
  ASSERT_EQ(d->ncon, 4);
  std::array<int, 4> seen{};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const int other = con.geom1 == floor ? con.geom2 : con.geom1;
    EXPECT_TRUE(con.geom1 == floor || con.geom2 == floor);
    for (size_t w = 0; w < wheels.size(); ++w) seen[w] += other == wheels[w];
  }
  for (int count : seen) EXPECT_EQ(count, 1);
}

TEST_F(WheelchairStanding, AllFourWheelsCarryTheWeightByTheLeverRule) {
  settle();
  const int floor = id_of(m, mjOBJ_GEOM, "floor");
  const int drive_r = id_of(m, mjOBJ_GEOM, "wheel_right_collision");
  const int drive_l = id_of(m, mjOBJ_GEOM, "wheel_left_collision");
  const int chassis = id_of(m, mjOBJ_BODY, "chassis");

  // normal loads and contact x (world) per wheel; rear = drive wheels
  double rear_N = 0.0, front_N = 0.0, right_N = 0.0, left_N = 0.0;
  double rear_x_sum = 0.0, front_x_sum = 0.0;
  for (int c = 0; c < d->ncon; ++c) {
    mjtNum f[6];
    mj_contactForce(m, d, c, f);
    const mjContact& con = d->contact[c];
    const int geom = con.geom1 == floor ? con.geom2 : con.geom1;
    EXPECT_GT(f[0], 0.0) << mj_id2name(m, mjOBJ_GEOM, geom);
    if (geom == drive_r || geom == drive_l) {
      rear_N += f[0];
      rear_x_sum += f[0] * con.pos[0];
      (geom == drive_r ? right_N : left_N) = f[0];
    } else {
      front_N += f[0];
      front_x_sum += f[0] * con.pos[0];
    }
  }
  const double weight_N = mj_getTotalmass(m) * kGravity_mps2;
  EXPECT_WITHIN(rear_N + front_N, weight_N, relative(1e-3));
  EXPECT_WITHIN(right_N, left_N, relative(1e-6));

  // lever rule about the drive-wheel contacts with the chair's centre of mass
  const double x_rear = rear_x_sum / rear_N;
  const double x_front = front_x_sum / front_N;
  const double x_com = d->subtree_com[3 * chassis];
  EXPECT_WITHIN(front_N / weight_N, (x_com - x_rear) / (x_front - x_rear), absolute(0.01));
  // a rear-drive chair carries 60-75 % on its drive wheels
  EXPECT_GT(rear_N / weight_N, 0.60);
  EXPECT_LT(rear_N / weight_N, 0.75);
}

TEST_F(WheelchairStanding, ControllersStaticLoadSplitMatchesTheContactSolve) {
  settle();
  const int floor = id_of(m, mjOBJ_GEOM, "floor");
  const int drive_r = id_of(m, mjOBJ_GEOM, "wheel_right_collision");
  double right_N = 0.0;
  for (int c = 0; c < d->ncon; ++c) {
    mjtNum f[6];
    mj_contactForce(m, d, c, f);
    const mjContact& con = d->contact[c];
    if ((con.geom1 == floor ? con.geom2 : con.geom1) == drive_r) right_N = f[0];
  }
  // the model's sourced values: m, m_w, d from the compiled model, the 0.47 m wheelbase of
  // models/README.md; the lever rule with the whole chair's centre of mass x_G, not d
  const PlatformFromModel pm = platform_from_model(m);
  wheeltwin::control::PlatformParams p;
  p.m_kg = pm.m_kg;
  p.m_w_kg = pm.m_w_kg;
  p.d_m = pm.d_m;
  p.g_mps2 = kGravity_mps2;
  const double split_N = wheeltwin::control::models::static_normal_loads(p, 0.47).x();
  EXPECT_WITHIN(split_N, right_N, relative(0.01));
}

TEST_F(WheelchairStanding, StandsLevelWithAPlausibleCentreOfMassHeight) {
  settle();
  const int chassis = id_of(m, mjOBJ_BODY, "chassis");
  // occupied power chairs: centre of mass 0.4-0.6 m above the floor
  const double com_z = d->subtree_com[3 * chassis + 2];
  EXPECT_GT(com_z, 0.40);
  EXPECT_LT(com_z, 0.60);
  // pitch from the sinks of the tyres into the floor stays below 0.5 deg
  const mjtNum* R = d->xmat + 9 * chassis;
  EXPECT_WITHIN(std::asin(R[6]), 0.0, absolute(0.5 * std::numbers::pi / 180.0));
  // P stays at wheel-centre height within the few millimetres of contact softness
  EXPECT_WITHIN(d->xpos[3 * chassis + 2], 0.17, absolute(0.003));
}

TEST_F(WheelchairStanding, ImuReadsGravityAndNoRotationAtRest) {
  settle();
  const double* accel = d->sensordata + sensor_adr(m, "imu_accel");
  const double* gyro = d->sensordata + sensor_adr(m, "imu_gyro");
  const double* quat = d->sensordata + sensor_adr(m, "imu_quat");
  // specific force points up; a small x from the static pitch
  EXPECT_WITHIN(std::hypot(accel[0], accel[1], accel[2]), kGravity_mps2, relative(1e-3));
  EXPECT_WITHIN(accel[2], kGravity_mps2, relative(1e-3));
  for (int i = 0; i < 3; ++i) EXPECT_WITHIN(gyro[i], 0.0, absolute(1e-6));
  EXPECT_WITHIN(std::abs(quat[0]), 1.0, absolute(1e-4));
}

TEST_F(WheelchairStanding, RangefindersSeeNothingOnAnEmptyFloor) {
  // level chair: rays are horizontal and must not hit the chair's own geoms
  mj_forward(m, d);
  for (const char* name : {"range_0", "range_1", "range_2", "range_3"}) {
    EXPECT_WITHIN(d->sensordata[sensor_adr(m, name)], -1.0, absolute(1e-12)) << name;
  }
}

TEST_F(WheelchairStanding, RangefindersMeasureAlongTheirSiteZAxis) {
  // pitch the chair 20 deg nose down: each ray meets the floor at z_site / -dz
  const int root = qpos_of(m, "root");
  const double half = 0.5 * 20.0 * std::numbers::pi / 180.0;
  d->qpos[root + 2] = 0.5;
  d->qpos[root + 3] = std::cos(half);
  d->qpos[root + 4] = 0.0;
  d->qpos[root + 5] = std::sin(half);
  d->qpos[root + 6] = 0.0;
  mj_forward(m, d);
  for (int i = 0; i < 4; ++i) {
    const std::string site = "us_" + std::to_string(i);
    const std::string sensor = "range_" + std::to_string(i);
    const int s = id_of(m, mjOBJ_SITE, site.c_str());
    const double z = d->site_xpos[3 * s + 2];
    const double dz = d->site_xmat[9 * s + 8];  // world z of the site's z axis
    ASSERT_LT(dz, 0.0) << site;
    EXPECT_WITHIN(d->sensordata[sensor_adr(m, sensor.c_str())], z / -dz, relative(1e-9)) << sensor;
  }
}

TEST_F(WheelchairStanding, RangefindersPointForwardSplayedFromRightToLeft) {
  mj_forward(m, d);
  double previous_y = -1.0;
  for (int i = 0; i < 4; ++i) {
    const std::string site = "us_" + std::to_string(i);
    const int s = id_of(m, mjOBJ_SITE, site.c_str());
    const mjtNum* R = d->site_xmat + 9 * s;
    // z axis mostly forward and horizontal, y component increasing from us_0 to us_3
    EXPECT_GT(R[2], 0.8) << site;
    EXPECT_WITHIN(R[8], 0.0, absolute(1e-9)) << site;
    EXPECT_GT(R[5], previous_y) << site;
    previous_y = R[5];
    // mounted 0.3-0.45 m above the floor
    EXPECT_GT(d->site_xpos[3 * s + 2], 0.30) << site;
    EXPECT_LT(d->site_xpos[3 * s + 2], 0.45) << site;
  }
}

}  // namespace
}  // namespace wheeltwin::model_test
