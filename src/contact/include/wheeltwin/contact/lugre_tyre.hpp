// The LuGre tyre of the drive wheels (the dissertation, ch. 3.3): a coupled two-dimensional bristle
// patch (control/lugre_patch.hpp) for traction and cornering with one friction budget, and a
// one-dimensional LuGre bristle for the patch's spin (bore) moment, on the road condition
// under each wheel. The drive-wheel geoms must have normal-only contact (see
// prepare_chair()): MuJoCo supplies the load, this model every tangential force.
#pragma once

#include "wheeltwin/contact/patch_contact.hpp"
#include "wheeltwin/scenario/road_spec.hpp"

namespace wheeltwin::contact {

/// LuGre tyre contact. Law state per wheel: [z_x, z_y, z_bore] [m].
class LugreTyre final : public PatchContact {
 public:
  /// wheels: the wheels it drives; road: road conditions; tyre: parameters (the LuGre patch
  /// and the bore radius).
  LugreTyre(const TyreWheels& wheels, const RoadMap& road, const scenario::TyreSpec& tyre);
  const char* name() const noexcept override {
    return input::to_string(scenario::ContactKind::kLugre);
  }
  const control::lugre::PatchParams& params() const noexcept { return params_; }

 protected:
  void law_step(const double* state, const double slip_mps[3], double theta, double normal_load_N,
                double ground_speed_mps, double dt_s, double* state_out,
                PatchLawStep& out) const noexcept override;

 private:
  control::lugre::PatchParams params_;
  control::lugre::PatchParams bore_;  // isotropic longitudinal set, used on (v_bore, 0)
};

}  // namespace wheeltwin::contact
