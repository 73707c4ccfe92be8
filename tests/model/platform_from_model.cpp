#include "platform_from_model.hpp"

#include <array>
#include <cmath>

#include "wheelchair_model.hpp"

namespace wheeltwin::model_test {
namespace {

using Vec3 = std::array<double, 3>;

// position of world point p in the chassis frame
Vec3 in_chassis(const mjData* d, int chassis, const mjtNum* p) {
  const mjtNum* R = d->xmat + 9 * chassis;
  const mjtNum* o = d->xpos + 3 * chassis;
  Vec3 out{};
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) out[i] += R[3 * k + i] * (p[k] - o[k]);
  }
  return out;
}

// inertia of body b about its centre of mass around world direction a
double inertia_about(const mjModel* m, const mjData* d, int b, const Vec3& a) {
  const mjtNum* R = d->ximat + 9 * b;
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    // component of a along the k-th principal axis (column k of ximat)
    const double c = R[k] * a[0] + R[3 + k] * a[1] + R[6 + k] * a[2];
    sum += m->body_inertia[3 * b + k] * c * c;
  }
  return sum;
}

}  // namespace

PlatformFromModel platform_from_model(const mjModel* m) {
  const int chassis = id_of(m, mjOBJ_BODY, "chassis");
  const int wheel_r = id_of(m, mjOBJ_BODY, "wheel_right");
  const int wheel_l = id_of(m, mjOBJ_BODY, "wheel_left");
  const int joint_r = id_of(m, mjOBJ_JOINT, "wheel_right_joint");
  const int joint_l = id_of(m, mjOBJ_JOINT, "wheel_left_joint");
  const int tyre_r = id_of(m, mjOBJ_GEOM, "wheel_right_collision");

  // kinematics at qpos0
  DataPtr data(mj_makeData(m));
  mjData* d = data.get();
  mj_kinematics(m, d);
  const mjtNum* Rc = d->xmat + 9 * chassis;
  const Vec3 up{Rc[2], Rc[5], Rc[8]};  // chassis z in world

  PlatformFromModel p;
  p.m_kg = mj_getTotalmass(m);
  p.m_w_kg = 0.5 * (m->body_mass[wheel_r] + m->body_mass[wheel_l]);
  p.m_c_kg = p.m_kg - 2.0 * p.m_w_kg;

  // body centre of mass C: every body of the chair except the drive wheels
  Vec3 moment{};
  double mass = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    if (b == wheel_r || b == wheel_l || m->body_rootid[b] != chassis) continue;
    const Vec3 c = in_chassis(d, chassis, d->xipos + 3 * b);
    for (int i = 0; i < 3; ++i) moment[i] += m->body_mass[b] * c[i];
    mass += m->body_mass[b];
  }
  p.d_m = moment[0] / mass;
  p.C_y_m = moment[1] / mass;
  p.C_z_m = moment[2] / mass;

  // body yaw inertia about the vertical through C (parallel-axis theorem per body)
  for (int b = 1; b < m->nbody; ++b) {
    if (b == wheel_r || b == wheel_l || m->body_rootid[b] != chassis) continue;
    const Vec3 c = in_chassis(d, chassis, d->xipos + 3 * b);
    const double dx = c[0] - p.d_m;
    const double dy = c[1] - p.C_y_m;
    p.I_c_kgm2 += inertia_about(m, d, b, up) + m->body_mass[b] * (dx * dx + dy * dy);
  }

  // drive wheels: vertical diameter, spin axis (joint axis), armature
  p.I_m_kgm2 = 0.5 * (inertia_about(m, d, wheel_r, up) + inertia_about(m, d, wheel_l, up));
  const mjtNum* ar = d->xaxis + 3 * joint_r;
  const mjtNum* al = d->xaxis + 3 * joint_l;
  const double spin = 0.5 * (inertia_about(m, d, wheel_r, {ar[0], ar[1], ar[2]}) +
                             inertia_about(m, d, wheel_l, {al[0], al[1], al[2]}));
  p.armature_kgm2 =
      0.5 * (m->dof_armature[m->jnt_dofadr[joint_r]] + m->dof_armature[m->jnt_dofadr[joint_l]]);
  p.I_w_kgm2 = spin + p.armature_kgm2;

  // geometry: half track from the wheel centres, radius from the collision sphere
  const Vec3 wr = in_chassis(d, chassis, d->xpos + 3 * wheel_r);
  const Vec3 wl = in_chassis(d, chassis, d->xpos + 3 * wheel_l);
  p.R_m = 0.5 * std::hypot(wl[0] - wr[0], wl[1] - wr[1], wl[2] - wr[2]);
  p.r_m = m->geom_size[3 * tyre_r];

  p.I_kgm2 = p.I_c_kgm2 + 2.0 * p.I_m_kgm2 + 2.0 * p.m_w_kg * (p.d_m * p.d_m + p.R_m * p.R_m);
  return p;
}

}  // namespace wheeltwin::model_test
