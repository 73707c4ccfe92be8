// MuJoCo's own (regularised Coulomb) friction on the drive wheels: the baseline contact.
#pragma once

#include "wheeltwin/contact/contact_model.hpp"
#include "wheeltwin/scenario/road_spec.hpp"

namespace wheeltwin::contact {

/// Leaves MuJoCo's friction on the drive wheels; reports loads and kinematic slip.
class NativeFriction final : public ContactModel {
 public:
  explicit NativeFriction(const model::ChairModel& chair)
      : ids_(chair.ids), platform_(chair.platform) {}
  const char* name() const noexcept override {
    return input::to_string(scenario::ContactKind::kMujoco);
  }
  WheelContact wheels(const mjModel* m, const mjData* d) const noexcept override;

 private:
  model::ChairIds ids_;
  control::PlatformParams platform_;
};

}  // namespace wheeltwin::contact
