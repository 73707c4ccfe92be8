#include "wheeltwin/contact/contact_factory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "relaxation_tyre.hpp"
#include "wheeltwin/contact/lugre_tyre.hpp"
#include "wheeltwin/contact/native_friction.hpp"

namespace wheeltwin::contact {
namespace {

bool is_tyre_model(const scenario::RoadSpec& road) {
  return road.contact == scenario::ContactKind::kLugre ||
         road.contact == scenario::ContactKind::kRelaxation;
}

}  // namespace

int contact_state_size(const scenario::RoadSpec& road) {
  return is_tyre_model(road) ? 2 * PatchContact::kSlotsPerWheel : 0;
}

model::ChairModel prepare_chair(const model::ChairModel& chair, const scenario::RoadSpec& road) {
  mjModel* m = mj_copyModel(nullptr, chair.model.get());
  if (!m) throw std::runtime_error("prepare_chair: mj_copyModel failed");
  if (is_tyre_model(road)) {
    // normal-only drive-wheel contact: MuJoCo the load, the tyre model every tangential force
    for (int g : chair.ids.wheel_geom) {
      m->geom_condim[g] = 1;
      m->geom_priority[g] = 1;
    }
  }
  if (road.slope_rad != 0.0) {
    const double g = std::sqrt(mju_dot3(m->opt.gravity, m->opt.gravity));
    m->opt.gravity[0] = -g * std::sin(road.slope_rad) * std::cos(road.slope_heading_rad);
    m->opt.gravity[1] = -g * std::sin(road.slope_rad) * std::sin(road.slope_heading_rad);
    m->opt.gravity[2] = -g * std::cos(road.slope_rad);
  }
  m->nuserdata = std::max(m->nuserdata, contact_state_size(road));
  model::ChairModel out = chair;
  out.userdata_size = m->nuserdata;
  out.model = std::shared_ptr<const mjModel>(m, model::ModelDeleter{});
  model::refresh_model_without_sensors(out);
  return out;
}

std::unique_ptr<ContactModel> make_contact_model(const scenario::RoadSpec& road,
                                                 const model::ChairModel& chair) {
  const TyreWheels wheels = TyreWheels::of_chair(chair.ids);
  switch (road.contact) {
    case scenario::ContactKind::kMujoco:
      return std::make_unique<NativeFriction>(chair);
    case scenario::ContactKind::kLugre:
      return std::make_unique<LugreTyre>(wheels, RoadMap(road), road.tyre);
    case scenario::ContactKind::kRelaxation:
      return std::make_unique<RelaxationTyre>(wheels, RoadMap(road), road.tyre);
  }
  throw std::runtime_error("unknown contact model");
}

}  // namespace wheeltwin::contact
