// A single wheel on a plane in MuJoCo (the dissertation's single-wheel model, eq. 3.14-3.19):
// a cart of mass M - m_w on x and z slides carrying a wheel on a hinge, the wheel a sphere with
// normal-only contact so that the tyre model supplies the friction.
#pragma once

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "wheeltwin/contact/lugre_tyre.hpp"

namespace wheeltwin::contact::testing {

/// Rig settings.
struct RigSpec {
  double wheel_inertia_kgm2 = 0.1;  ///< Spin inertia J [kg m^2].
  double total_mass_kg = 80.0;      ///< M: cart plus wheel [kg].
  bool cart_fixed_in_x = false;     ///< No x slide (the ground speed stays 0).
  double timestep_s = 0.001;
};

/// The rig's MuJoCo model and data with a tyre model on its wheel.
class SingleWheelRig {
 public:
  SingleWheelRig(const RigSpec& spec, const scenario::TyreSpec& tyre, double theta) : spec_(spec) {
    const std::string xml = mjcf(spec);
    char error[500] = "";
    auto vfs = std::make_unique<mjVFS>();  // large: keep it off the stack
    mj_defaultVFS(vfs.get());
    mj_makeEmptyFileVFS(vfs.get(), "rig.xml", static_cast<int>(xml.size()));
    const int f = mj_findFileVFS(vfs.get(), "rig.xml");
    std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[f]));
    m_ = mj_loadXML("rig.xml", vfs.get(), error, sizeof(error));
    mj_deleteVFS(vfs.get());
    if (!m_) throw std::runtime_error(std::string("rig: ") + error);
    m_->nuserdata = PatchContact::kSlotsPerWheel;
    d_ = mj_makeData(m_);
    TyreWheels w;
    w.count = 1;
    w.body[0] = mj_name2id(m_, mjOBJ_BODY, "wheel");
    w.geom[0] = mj_name2id(m_, mjOBJ_GEOM, "tyre");
    w.dof[0] = m_->jnt_dofadr[mj_name2id(m_, mjOBJ_JOINT, "spin")];
    spin_dof_ = w.dof[0];
    x_dof_ = spec.cart_fixed_in_x ? -1 : m_->jnt_dofadr[mj_name2id(m_, mjOBJ_JOINT, "x")];
    tyre_ = std::make_unique<LugreTyre>(w, RoadMap(theta), tyre);
    mj_forward(m_, d_);
    tyre_->reset(m_, d_);
  }
  ~SingleWheelRig() {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }
  SingleWheelRig(const SingleWheelRig&) = delete;
  SingleWheelRig& operator=(const SingleWheelRig&) = delete;

  /// One step with wheel torque tau_Nm, in the twin's order.
  void step(double tau_Nm) {
    mj_step1(m_, d_);
    d_->ctrl[0] = tau_Nm;
    mju_zero(d_->qfrc_applied, m_->nv);
    tyre_->apply(m_, d_);
    mj_step2(m_, d_);
    tyre_->after_step(m_, d_);
  }
  /// Zero-torque steps until the contact carries the rig.
  void settle(double duration_s) {
    const long n = std::lround(duration_s / m_->opt.timestep);
    for (long i = 0; i < n; ++i) step(0.0);
  }

  double friction_N() const { return tyre_->applied_force_N(d_, 0)[0]; }
  double bristle_m() const { return tyre_->law_state(d_, 0)[0]; }
  double normal_load_N() const { return tyre_->wheels(m_, d_).normal_load_N[0]; }
  double spin_radps() const { return d_->qvel[spin_dof_]; }
  double speed_mps() const { return x_dof_ >= 0 ? d_->qvel[x_dof_] : 0.0; }
  void set_spin_radps(double w) { d_->qvel[spin_dof_] = w; }
  /// Distance from the wheel centre to the contact point: the rolling radius the tyre sees [m].
  double rolling_radius_m() const {
    const int b = mj_name2id(m_, mjOBJ_BODY, "wheel");
    return d_->ncon > 0 ? d_->xpos[3 * b + 2] - d_->contact[0].pos[2] : 0.0;
  }
  const mjModel* model() const { return m_; }
  mjData* data() { return d_; }
  const LugreTyre& tyre() const { return *tyre_; }

 private:
  static std::string mjcf(const RigSpec& s) {
    const double m_w = 3.0;
    return std::string(R"(<mujoco><option timestep=")") + std::to_string(s.timestep_s) +
           R"(" integrator="Euler"/><worldbody>
  <geom name="floor" type="plane" size="500 5 0.1" contype="1" conaffinity="2"/>
  <body name="cart" pos="0 0 0.17">)" +
           (s.cart_fixed_in_x ? "" : R"(<joint name="x" type="slide" axis="1 0 0"/>)") +
           R"(<joint name="z" type="slide" axis="0 0 1"/>
    <inertial pos="0 0 0" mass=")" +
           std::to_string(s.total_mass_kg - m_w) + R"(" diaginertia="1 1 1"/>
    <body name="wheel">
      <joint name="spin" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 0" mass=")" +
           std::to_string(m_w) + R"(" diaginertia=")" +
           std::to_string(0.5 * s.wheel_inertia_kgm2 + 0.01) + " " +
           std::to_string(s.wheel_inertia_kgm2) + " " +
           std::to_string(0.5 * s.wheel_inertia_kgm2 + 0.01) + R"("/>
      <geom name="tyre" type="sphere" size="0.17" contype="2" conaffinity="1" condim="1"
            priority="1"/>
    </body>
  </body></worldbody>
  <actuator><motor name="motor" joint="spin" gear="1"/></actuator></mujoco>)";
  }

  RigSpec spec_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::unique_ptr<LugreTyre> tyre_;
  int spin_dof_ = -1, x_dof_ = -1;
};

/// The Canudas de Wit and Tsiotras 1999 set of the dissertation (ch. 3).
inline scenario::TyreSpec dissertation_tyre() {
  scenario::TyreSpec t;
  t.name = "canudas_tsiotras_1999";
  t.lugre = control::lugre::isotropic(control::lugre::Params{40.0, 4.9487, 0.0018, 0.5, 0.9, 12.5});
  return t;
}

/// The twin's default set (models/tyres/wheelchair_pneumatic_indoor.yaml).
inline scenario::TyreSpec indoor_tyre() {
  scenario::TyreSpec t;
  t.lugre.longitudinal = control::lugre::Params{300.0, 5.0, 0.005, 0.7, 0.9, 0.1};
  t.lugre.sigma0_lat_per_m = 200.0;
  t.lugre.sigma1_lat_s_per_m = 4.0;
  t.lugre.sigma2_lat_s_per_m = 0.005;
  t.bore_radius_m = 0.015;
  return t;
}

}  // namespace wheeltwin::contact::testing
