// The whole chair (models/wheelchair.xml) on a road, with the road's contact model, for the
// contact tests.
#pragma once

#include <memory>

#include "wheeltwin/contact/contact_factory.hpp"
#include "wheeltwin/contact/road_map.hpp"
#include "wheeltwin/model/chassis_state.hpp"
#include "wheeltwin/scenario/road_loader.hpp"
#include "wheeltwin/sim/simulation.hpp"

namespace wheeltwin::contact::testing {

/// A road with the given contact model and the twin's default tyre file.
inline scenario::RoadSpec road_with(const std::string& contact, double theta = 1.0) {
  scenario::RoadSpec road;
  road.contact = *input::parse<scenario::ContactKind>(contact);
  road.theta = theta;
  road.tyre = scenario::load_tyre(scenario::tyre_file("wheelchair_pneumatic_indoor"));
  return road;
}

/// Options of a ChairRig beyond the road and the timestep.
struct RigOptions {
  bool energy = false;                ///< MuJoCo computes kinetic and potential energy.
  bool anti_tip_rollers = true;       ///< The anti-tip rollers collide (off: tyre-only studies).
  bool frictionless_casters = false;  ///< Casters carry load only (normal-only contact).
  bool undamped_joints = false;       ///< No joint damping (wheel and caster bearings).
  bool locked_swivels = false;        ///< Casters held trailing straight (a stiff swivel spring).
  double contact_timeconst_s =
      0.0;  ///< Stiffer ground contacts (solref time constant; 0: model's).
};

/// The chair, prepared for road, and one run on it.
struct ChairRig {
  ChairRig(const scenario::RoadSpec& road, double timestep_s, RigOptions options = {}) {
    model::PlantChanges c;
    c.nuserdata = contact_state_size(road);
    c.timestep_s = timestep_s;
    c.extra_world_xml = road_world_xml(road);
    base = model::load_chair_model(WHEELTWIN_TEST_MODEL, c);
    plant = prepare_chair(base, road);
    if (options.energy || !options.anti_tip_rollers || options.frictionless_casters ||
        options.undamped_joints || options.locked_swivels || options.contact_timeconst_s > 0.0) {
      mjModel* m = mj_copyModel(nullptr, plant.model.get());
      if (options.energy) m->opt.enableflags |= mjENBL_ENERGY;
      for (const char* g : {"anti_tip_right_collision", "anti_tip_left_collision"}) {
        if (options.anti_tip_rollers) break;
        const int id = mj_name2id(m, mjOBJ_GEOM, g);
        m->geom_contype[id] = 0;
        m->geom_conaffinity[id] = 0;
      }
      for (const char* g : {"caster_right_collision", "caster_left_collision"}) {
        if (!options.frictionless_casters) break;
        // the contact takes the higher priority's condim (else the larger of the two)
        const int id = mj_name2id(m, mjOBJ_GEOM, g);
        m->geom_condim[id] = 1;
        m->geom_priority[id] = 10;
      }
      if (options.undamped_joints) {
        for (int i = 0; i < m->nv; ++i) m->dof_damping[i] = 0.0;
      }
      for (const char* j : {"caster_right_swivel", "caster_left_swivel"}) {
        if (!options.locked_swivels) break;
        // stiff and damped about the trailing pose (qpos_spring = qpos0), well inside the
        // explicit stability limits at 1 ms
        const int id = mj_name2id(m, mjOBJ_JOINT, j);
        m->jnt_stiffness[id] = 500.0;
        m->dof_damping[m->jnt_dofadr[id]] = 2.0;
      }
      if (options.contact_timeconst_s > 0.0) {
        for (int g = 0; g < m->ngeom; ++g) m->geom_solref[mjNREF * g] = options.contact_timeconst_s;
      }
      plant.model = std::shared_ptr<const mjModel>(m, model::ModelDeleter{});
      plant.platform = model::derive_platform(plant.model.get(), plant.ids);
    }
    run = std::make_unique<sim::Simulation>(plant, make_contact_model(road, plant),
                                            sim::PhysicsSettings{});
  }
  model::ChassisState state() const {
    return model::chassis_state(run->model(), run->data(), plant.ids);
  }
  double wheel_angle_rad(int i) const { return run->data()->qpos[plant.ids.wheel_qpos[i]]; }
  double wheel_rate_radps(int i) const { return run->data()->qvel[plant.ids.wheel_dof[i]]; }

  model::ChairModel base, plant;
  std::unique_ptr<sim::Simulation> run;
};

}  // namespace wheeltwin::contact::testing
