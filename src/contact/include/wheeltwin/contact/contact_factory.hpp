// Chooses the drive-wheel contact model a scenario's road asks for, and prepares the plant
// model for it.
#pragma once

#include <memory>

#include "wheeltwin/contact/contact_model.hpp"
#include "wheeltwin/scenario/road_spec.hpp"

namespace wheeltwin::contact {

/// mjData.userdata slots the road's contact model needs (reserve them when loading the model).
int contact_state_size(const scenario::RoadSpec& road);

/// A copy of chair whose mjModel the road's contact model can run on: for a tyre model
/// ("lugre", "relaxation") the drive-wheel geoms get normal-only contact (condim 1, priority
/// 1, so the casters keep MuJoCo friction); a road slope tilts gravity (the ground plane is
/// then the slope); userdata is reserved. Ids and platform are kept. The original is untouched.
model::ChairModel prepare_chair(const model::ChairModel& chair, const scenario::RoadSpec& road);

/// Makes the contact model for road on chair. Throws std::runtime_error for an unknown model.
std::unique_ptr<ContactModel> make_contact_model(const scenario::RoadSpec& road,
                                                 const model::ChairModel& chair);

}  // namespace wheeltwin::contact
