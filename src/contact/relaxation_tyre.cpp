#include "relaxation_tyre.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::contact {

RelaxationTyre::RelaxationTyre(const TyreWheels& wheels, const RoadMap& road,
                               const scenario::TyreSpec& tyre)
    : PatchContact(wheels, road, tyre.bore_radius_m),
      C_fx_N_per_m_(tyre.carcass_stiffness_N_per_m),
      C_fk_N_(tyre.slip_stiffness_N),
      min_speed_mps_(tyre.relaxation_min_speed_mps),
      mu_s_(tyre.lugre.longitudinal.mu_s) {}

void RelaxationTyre::law_step(const double* state, const double slip_mps[3], double theta,
                              double normal_load_N, double ground_speed_mps, double dt_s,
                              double* state_out, PatchLawStep& out) const noexcept {
  // carcass update: exact for frozen slip and speed
  const double a = C_fx_N_per_m_ * std::max(std::abs(ground_speed_mps), min_speed_mps_) / C_fk_N_;
  const double decay = std::exp(-a * dt_s);
  const double gain = -std::expm1(-a * dt_s) / a;
  double f[3];
  for (int r = 0; r < 3; ++r) {
    state_out[r] = state[r] * decay + slip_mps[r] * gain;
    f[r] = C_fx_N_per_m_ * state_out[r];
  }
  // friction limit: clip the traction-cornering force (and its deflection) to the circle
  const double limit = mu_s_ * std::max(normal_load_N, 0.0) / theta;
  const double planar = std::hypot(f[0], f[1]);
  const double k = planar > limit ? limit / planar : 1.0;
  const double kb = std::abs(f[2]) > limit ? limit / std::abs(f[2]) : 1.0;
  for (int r = 0; r < 3; ++r) {
    const double scale = r < 2 ? k : kb;
    state_out[r] *= scale;
    out.force_N[r] = f[r] * scale;
    out.slope_Ns_per_m[r] = scale < 1.0 ? 0.0 : C_fx_N_per_m_ * gain;
  }
}

}  // namespace wheeltwin::contact
