// The platform parameters the twin derives from the MJCF chair (and hands to every
// controller) against MuJoCo's own composite mass matrix: an independent computation.
#include <gtest/gtest.h>

#include <vector>

#include "wheeltwin/model/chair_model.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace {

using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

TEST(DerivedPlatform, MassesAndInertiasAgreeWithMuJoCosMassMatrix) {
  const auto chair =
      wheeltwin::model::load_chair_model(WHEELTWIN_SOURCE_DIR "/models/wheelchair.xml");
  const mjModel* m = chair.model.get();
  const auto& p = chair.platform;
  // the pose the derivation uses: the chair settled on its soft contacts
  mjData* d = mj_makeData(m);
  wheeltwin::model::settle_standing(m, d);
  std::vector<mjtNum> M(static_cast<std::size_t>(m->nv * m->nv));
  mj_fullM(m, M.data(), d->qM);
  const auto at = [&](int i, int j) { return M[static_cast<std::size_t>(i * m->nv + j)]; };
  const int root = chair.ids.root_qvel;
  // the vertical in the chassis frame (the free joint's rotations are local)
  const double* R = d->xmat + 9 * chair.ids.chassis_body;
  const double up[3] = {R[6], R[7], R[8]};
  double yaw_P = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) yaw_P += up[i] * up[j] * at(root + 3 + i, root + 3 + j);
  mj_deleteData(d);

  // translation carries the total mass; yaw about the vertical through P is
  // I + m_c d^2 - 2 m_w d^2 in the dissertation's definition I = I_c + 2 I_m + 2 m_w (d^2 + R^2)
  EXPECT_WITHIN(p.m_kg, at(root, root), relative(1e-9));
  const double m_c = p.m_kg - 2.0 * p.m_w_kg;
  EXPECT_WITHIN(p.I_kgm2, yaw_P - m_c * p.d_m * p.d_m + 2.0 * p.m_w_kg * p.d_m * p.d_m,
                relative(1e-9));
  // drive-wheel spin: body inertia plus motor armature
  EXPECT_WITHIN(p.I_w_kgm2, at(chair.ids.wheel_dof[0], chair.ids.wheel_dof[0]), relative(1e-9));
  // loaded rolling radius: the collision sphere less a sub-millimetre static penetration
  const double sphere_r = m->geom_size[3 * chair.ids.wheel_geom[0]];
  EXPECT_LT(p.r_m, sphere_r);
  EXPECT_WITHIN(p.r_m, sphere_r, absolute(1e-3));
  EXPECT_GT(p.d_m, 0.0);
  EXPECT_GT(p.R_m, 0.2);
}

}  // namespace
