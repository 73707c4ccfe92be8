// The relaxation-length tyre of the over-actuated-vehicle thesis, for comparison with LuGre behind
// the same hook:
//   u' + (C_fx |V| / C_fk) u = s,   F = C_fx u,
// s the patch slip velocity (r_e w - V_x longitudinally), V the wheel-centre ground speed
// (floored), C_fx the carcass stiffness [N/m], C_fk the slip stiffness [N]; relaxation length
// C_fk / C_fx. The seed's text lost the product's layout; this is the dimensionally
// consistent form, whose steady state is F = C_fk s / |V| (slip stiffness x slip ratio). The
// same law acts laterally and on the spin at the bore radius, and the force is clipped to the
// friction circle mu_s F_n / theta (the seed's model has no limit of its own).
#pragma once

#include "wheeltwin/contact/patch_contact.hpp"
#include "wheeltwin/scenario/road_spec.hpp"

namespace wheeltwin::contact {

/// Relaxation-length tyre contact. Law state per wheel: carcass deflections [u_x, u_y, u_bore] [m].
class RelaxationTyre final : public PatchContact {
 public:
  RelaxationTyre(const TyreWheels& wheels, const RoadMap& road, const scenario::TyreSpec& tyre);
  const char* name() const noexcept override {
    return input::to_string(scenario::ContactKind::kRelaxation);
  }

 protected:
  bool needs_ground_speed() const noexcept override { return true; }
  void law_step(const double* state, const double slip_mps[3], double theta, double normal_load_N,
                double ground_speed_mps, double dt_s, double* state_out,
                PatchLawStep& out) const noexcept override;

 private:
  double C_fx_N_per_m_;
  double C_fk_N_;
  double min_speed_mps_;
  double mu_s_;
};

}  // namespace wheeltwin::contact
