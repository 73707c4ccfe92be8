// The compiled wheelchair model holds exactly the masses and derived platform quantities
// of the parameter table in models/README.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <iterator>
#include <vector>

#include "platform_from_model.hpp"
#include "wheelchair_model.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::model_test {
namespace {

using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

// body masses of models/README.md, table "Bodies" [kg]
struct BodyMass {
  const char* name;
  double mass_kg;
};
constexpr BodyMass kBodyMasses[] = {
    {"chassis", 4.0},
    {"frame", 38.0},
    {"battery_pack", 48.0},
    {"seat", 22.0},
    {"occupant", 75.0},
    {"wheel_right", 3.0},
    {"wheel_left", 3.0},
    {"caster_right_fork", 0.8},
    {"caster_right_wheel", 1.0},
    {"caster_left_fork", 0.8},
    {"caster_left_wheel", 1.0},
};
constexpr double kTotalMass_kg = 196.6;
// wheel torque limit of models/README.md, table "Geometry and drive" [N m]
constexpr double kTorqueLimit_Nm = 60.0;

// derived quantities of models/README.md, table "Derived dissertation quantities"
constexpr double kTable_m_kg = 196.6;
constexpr double kTable_m_w_kg = 3.0;
constexpr double kTable_m_c_kg = 190.6;
constexpr double kTable_I_c_kgm2 = 8.485;
constexpr double kTable_I_m_kgm2 = 0.021;
constexpr double kTable_I_kgm2 = 9.130;
constexpr double kTable_I_w_kgm2 = 0.1609;
constexpr double kTable_R_m = 0.27;
constexpr double kTable_r_m = 0.17;
constexpr double kTable_d_m = 0.1661;
constexpr double kTable_C_z_m = 0.2796;

class WheelchairTable : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    model_ = load_wheelchair(error);
    ASSERT_NE(model_, nullptr) << wheelchair_path() << ": " << error;
  }
  ModelPtr model_;
};

TEST_F(WheelchairTable, LoadsWithTheExpectedDegreesOfFreedom) {
  const mjModel* m = model_.get();
  // free joint (7/6) + two wheels + two casters x (swivel, spin)
  EXPECT_EQ(m->nq, 7 + 2 + 4);
  EXPECT_EQ(m->nv, 6 + 2 + 4);
  EXPECT_EQ(m->nu, 2);
  EXPECT_EQ(m->opt.integrator, mjINT_EULER);
  EXPECT_WITHIN(m->opt.timestep, 0.001, absolute(1e-12));
  EXPECT_EQ(m->geom_type[id_of(m, mjOBJ_GEOM, "floor")], mjGEOM_PLANE);
  EXPECT_EQ(m->jnt_type[id_of(m, mjOBJ_JOINT, "root")], mjJNT_FREE);
}

TEST_F(WheelchairTable, DeclaresEveryNameTheTwinLooksUp) {
  const mjModel* m = model_.get();
  const struct {
    mjtObj type;
    std::vector<const char*> names;
  } groups[] = {
      {mjOBJ_BODY,
       {"chassis", "frame", "seat", "battery_pack", "occupant", "wheel_right", "wheel_left",
        "caster_right_fork", "caster_right_wheel", "caster_left_fork", "caster_left_wheel"}},
      {mjOBJ_JOINT,
       {"root", "wheel_right_joint", "wheel_left_joint", "caster_right_swivel", "caster_right_spin",
        "caster_left_swivel", "caster_left_spin"}},
      {mjOBJ_GEOM,
       {"floor", "wheel_right_collision", "wheel_left_collision", "caster_right_collision",
        "caster_left_collision"}},
      {mjOBJ_ACTUATOR, {"motor_right", "motor_left"}},
      {mjOBJ_SITE, {"imu", "us_0", "us_1", "us_2", "us_3"}},
  };
  for (const auto& group : groups) {
    for (const char* name : group.names) EXPECT_GE(mj_name2id(m, group.type, name), 0) << name;
  }
  // sensors and their dimensions
  const struct {
    const char* name;
    mjtSensor type;
    int dim;
  } sensors[] = {
      {"enc_right_pos", mjSENS_JOINTPOS, 1},  {"enc_left_pos", mjSENS_JOINTPOS, 1},
      {"enc_right_vel", mjSENS_JOINTVEL, 1},  {"enc_left_vel", mjSENS_JOINTVEL, 1},
      {"imu_accel", mjSENS_ACCELEROMETER, 3}, {"imu_gyro", mjSENS_GYRO, 3},
      {"imu_quat", mjSENS_FRAMEQUAT, 4},      {"range_0", mjSENS_RANGEFINDER, 1},
      {"range_1", mjSENS_RANGEFINDER, 1},     {"range_2", mjSENS_RANGEFINDER, 1},
      {"range_3", mjSENS_RANGEFINDER, 1},
  };
  for (const auto& s : sensors) {
    const int id = mj_name2id(m, mjOBJ_SENSOR, s.name);
    ASSERT_GE(id, 0) << s.name;
    EXPECT_EQ(m->sensor_type[id], s.type) << s.name;
    EXPECT_EQ(m->sensor_dim[id], s.dim) << s.name;
  }
}

TEST_F(WheelchairTable, MotorsCommandWheelTorqueWithinTheTorqueLimit) {
  const mjModel* m = model_.get();
  for (const char* name : {"motor_right", "motor_left"}) {
    const int a = id_of(m, mjOBJ_ACTUATOR, name);
    EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT) << name;
    EXPECT_WITHIN(m->actuator_gear[6 * a], 1.0, absolute(0.0));
    EXPECT_TRUE(m->actuator_ctrllimited[a]) << name;
    EXPECT_WITHIN(m->actuator_ctrlrange[2 * a], -kTorqueLimit_Nm, absolute(0.0));
    EXPECT_WITHIN(m->actuator_ctrlrange[2 * a + 1], kTorqueLimit_Nm, absolute(0.0));
  }
  EXPECT_EQ(m->actuator_trnid[2 * id_of(m, mjOBJ_ACTUATOR, "motor_right")],
            id_of(m, mjOBJ_JOINT, "wheel_right_joint"));
  EXPECT_EQ(m->actuator_trnid[2 * id_of(m, mjOBJ_ACTUATOR, "motor_left")],
            id_of(m, mjOBJ_JOINT, "wheel_left_joint"));
}

TEST_F(WheelchairTable, OnlyTheWheelAndAntiTipSpheresCanCollide) {
  const mjModel* m = model_.get();
  const int floor = id_of(m, mjOBJ_GEOM, "floor");
  const int wheels[] = {id_of(m, mjOBJ_GEOM, "wheel_right_collision"),
                        id_of(m, mjOBJ_GEOM, "wheel_left_collision"),
                        id_of(m, mjOBJ_GEOM, "caster_right_collision"),
                        id_of(m, mjOBJ_GEOM, "caster_left_collision"),
                        id_of(m, mjOBJ_GEOM, "anti_tip_right_collision"),
                        id_of(m, mjOBJ_GEOM, "anti_tip_left_collision")};
  const auto collide = [m](int a, int b) {
    return (m->geom_contype[a] & m->geom_conaffinity[b]) ||
           (m->geom_contype[b] & m->geom_conaffinity[a]);
  };
  for (int g = 0; g < m->ngeom; ++g) {
    const bool is_wheel = std::find(std::begin(wheels), std::end(wheels), g) != std::end(wheels);
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (is_wheel) {
      EXPECT_EQ(m->geom_type[g], mjGEOM_SPHERE) << name;
      EXPECT_TRUE(collide(g, floor)) << name;
      for (int w : wheels) EXPECT_FALSE(collide(g, w)) << name;
    } else if (g != floor) {
      EXPECT_EQ(m->geom_contype[g], 0) << (name ? name : "unnamed geom");
      EXPECT_EQ(m->geom_conaffinity[g], 0) << (name ? name : "unnamed geom");
    }
  }
}

TEST_F(WheelchairTable, BodyMassesMatchTheParameterTable) {
  const mjModel* m = model_.get();
  EXPECT_WITHIN(mj_getTotalmass(m), kTotalMass_kg, relative(0.01));
  double sum_kg = 0.0;
  for (const BodyMass& row : kBodyMasses) {
    const double mass_kg = m->body_mass[id_of(m, mjOBJ_BODY, row.name)];
    EXPECT_TRUE(wheeltwin::testing::within(mass_kg, row.mass_kg, relative(0.01), row.name));
    sum_kg += row.mass_kg;
  }
  // the table lists every massive body
  EXPECT_WITHIN(sum_kg, mj_getTotalmass(m), relative(1e-9));
}

TEST_F(WheelchairTable, DerivedQuantitiesMatchTheParameterTable) {
  const PlatformFromModel p = platform_from_model(model_.get());
  std::cout.precision(6);
  std::cout << "derived: m " << p.m_kg << " kg, m_w " << p.m_w_kg << " kg, m_c " << p.m_c_kg
            << " kg, I_c " << p.I_c_kgm2 << " kg m2, I_m " << p.I_m_kgm2 << " kg m2, I " << p.I_kgm2
            << " kg m2, I_w " << p.I_w_kgm2 << " kg m2 (armature " << p.armature_kgm2 << "), R "
            << p.R_m << " m, r " << p.r_m << " m, d " << p.d_m << " m, C_y " << p.C_y_m
            << " m, C_z " << p.C_z_m << " m\n";
  // the table rounds to four significant digits
  const auto tol = relative(5e-4);
  EXPECT_WITHIN(p.m_kg, kTable_m_kg, tol);
  EXPECT_WITHIN(p.m_w_kg, kTable_m_w_kg, tol);
  EXPECT_WITHIN(p.m_c_kg, kTable_m_c_kg, tol);
  EXPECT_WITHIN(p.I_c_kgm2, kTable_I_c_kgm2, tol);
  EXPECT_WITHIN(p.I_m_kgm2, kTable_I_m_kgm2, tol);
  EXPECT_WITHIN(p.I_kgm2, kTable_I_kgm2, tol);
  EXPECT_WITHIN(p.I_w_kgm2, kTable_I_w_kgm2, tol);
  EXPECT_WITHIN(p.R_m, kTable_R_m, tol);
  EXPECT_WITHIN(p.r_m, kTable_r_m, tol);
  EXPECT_WITHIN(p.d_m, kTable_d_m, tol);
  EXPECT_WITHIN(p.C_z_m, kTable_C_z_m, tol);
  // symmetric chair: C on the centre line
  EXPECT_WITHIN(p.C_y_m, 0.0, absolute(1e-9));
}

TEST_F(WheelchairTable, CentreOfMassIsAheadOfTheAxleAsInATypicalRearDriveChair) {
  const PlatformFromModel p = platform_from_model(model_.get());
  EXPECT_GT(p.d_m, 0.10);
  EXPECT_LT(p.d_m, 0.25);
}

TEST_F(WheelchairTable, DerivedInertiasAgreeWithMuJoCosMassMatrix) {
  const mjModel* m = model_.get();
  const PlatformFromModel p = platform_from_model(m);
  DataPtr data(mj_makeData(m));
  mjData* d = data.get();
  mj_forward(m, d);
  std::vector<mjtNum> M(static_cast<size_t>(m->nv) * m->nv);
  mj_fullM(m, M.data(), d->qM);
  const auto at = [&](int i, int j) { return M[static_cast<size_t>(i) * m->nv + j]; };

  // free joint: translation carries the total mass, dof 5 is yaw about the vertical through P
  const int root = qvel_of(m, "root");
  EXPECT_WITHIN(at(root, root), p.m_kg, relative(1e-9));
  // composite yaw inertia about P, moved to the dissertation's I: I = M_yaw - m_c |PC|^2 + 2 m_w
  // d^2
  const double pc2 = p.d_m * p.d_m + p.C_y_m * p.C_y_m;
  const double I_from_M = at(root + 5, root + 5) - p.m_c_kg * pc2 + 2.0 * p.m_w_kg * p.d_m * p.d_m;
  EXPECT_WITHIN(p.I_kgm2, I_from_M, relative(1e-9));
  // drive-wheel dof: spin inertia plus armature
  const int wr = qvel_of(m, "wheel_right_joint");
  const int wl = qvel_of(m, "wheel_left_joint");
  EXPECT_WITHIN(at(wr, wr), p.I_w_kgm2, relative(1e-9));
  EXPECT_WITHIN(at(wl, wl), p.I_w_kgm2, relative(1e-9));
}

}  // namespace
}  // namespace wheeltwin::model_test
