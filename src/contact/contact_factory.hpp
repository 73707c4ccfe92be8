// Chooses the drive-wheel contact model a scenario's road asks for.
#pragma once

#include <memory>

#include "contact/contact_model.hpp"
#include "scenario/road_spec.hpp"

namespace wheeltwin::contact {

/// mjData.userdata slots the road's contact model needs (reserve them when loading the model).
int contact_state_size(const scenario::RoadSpec& road);

/// Makes the contact model for road on chair. Throws std::runtime_error for an unknown model.
std::unique_ptr<ContactModel> make_contact_model(const scenario::RoadSpec& road,
                                                 const sim::ChairModel& chair);

}  // namespace wheeltwin::contact
