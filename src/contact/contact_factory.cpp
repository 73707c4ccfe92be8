#include "contact/contact_factory.hpp"

#include <stdexcept>

#include "contact/native_friction.hpp"

namespace wheeltwin::contact {

int contact_state_size(const scenario::RoadSpec& road) {
  (void)road;
  return 0;
}

std::unique_ptr<ContactModel> make_contact_model(const scenario::RoadSpec& road,
                                                 const sim::ChairModel& chair) {
  if (road.contact == "mujoco") return std::make_unique<NativeFriction>(chair);
  throw std::runtime_error("unknown contact model '" + road.contact + "'");
}

}  // namespace wheeltwin::contact
