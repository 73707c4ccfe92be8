#include "wheeltwin/contact/lugre_tyre.hpp"

namespace wheeltwin::contact {

LugreTyre::LugreTyre(const TyreWheels& wheels, const RoadMap& road, const scenario::TyreSpec& tyre)
    : PatchContact(wheels, road, tyre.bore_radius_m),
      params_(tyre.lugre),
      bore_(control::lugre::isotropic(tyre.lugre.longitudinal)) {}

void LugreTyre::law_step(const double* state, const double slip_mps[3], double theta,
                         double normal_load_N, double ground_speed_mps, double dt_s,
                         double* state_out, PatchLawStep& out) const noexcept {
  (void)ground_speed_mps;
  namespace lugre = control::lugre;
  // traction and cornering: the coupled patch
  const lugre::PatchStep t = lugre::step(params_, theta, Eigen::Vector2d(state[0], state[1]),
                                         Eigen::Vector2d(slip_mps[0], slip_mps[1]), dt_s);
  // bore: the one-dimensional law (a patch with purely longitudinal slip)
  const lugre::PatchStep b = lugre::step(bore_, theta, Eigen::Vector2d(state[2], 0.0),
                                         Eigen::Vector2d(slip_mps[2], 0.0), dt_s);
  state_out[0] = t.z_m[0];
  state_out[1] = t.z_m[1];
  state_out[2] = b.z_m[0];
  for (int r = 0; r < 2; ++r) {
    out.force_N[r] = normal_load_N * t.force_per_load[r];
    out.slope_Ns_per_m[r] = normal_load_N * t.slope_s_per_m[r];
  }
  out.force_N[2] = normal_load_N * b.force_per_load[0];
  out.slope_Ns_per_m[2] = normal_load_N * b.slope_s_per_m[0];
}

}  // namespace wheeltwin::contact
