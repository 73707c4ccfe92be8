// The compiled chair: a shared, read-only mjModel, the indices the twin needs into it, and
// the platform parameters derived from it (the dissertation's m, m_w, I, I_w, R, r, d).
#pragma once

#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "wheeltwin/control/types.hpp"

namespace wheeltwin::model {

/// Indices into the chair's mjModel, resolved once by name (see models/README.md).
struct ChairIds {
  int chassis_body = -1;         ///< Body "chassis"; its frame origin is the axle midpoint P.
  int root_qpos = -1;            ///< qpos address of the free joint "root" (x y z qw qx qy qz).
  int root_qvel = -1;            ///< qvel address of the free joint.
  int wheel_body[2] = {-1, -1};  ///< "wheel_right", "wheel_left".
  int wheel_qpos[2] = {-1, -1};  ///< qpos addresses of the wheel hinges.
  int wheel_dof[2] = {-1, -1};   ///< dof addresses of the wheel hinges.
  int wheel_geom[2] = {-1,
                       -1};  ///< Collision spheres "wheel_right_collision", "wheel_left_collision".
  int motor[2] = {-1, -1};   ///< Actuators "motor_right", "motor_left".
  int floor_geom = -1;       ///< Plane geom "floor".
  /// Optional collision spheres "caster_right_collision", "caster_left_collision" (-1: none).
  int caster_geom[2] = {-1, -1};
  /// Optional anti-tip roller spheres "anti_tip_right_collision", "anti_tip_left_collision".
  int anti_tip_geom[2] = {-1, -1};
  int occupant_body = -1;  ///< Body "occupant" (plant mismatch).
  // sensor addresses into sensordata
  int enc_pos[2] = {-1, -1};
  int enc_vel[2] = {-1, -1};
  int imu_accel = -1, imu_gyro = -1, imu_quat = -1;
  int range[4] = {-1, -1, -1, -1};
};

/// Frees an mjModel.
struct ModelDeleter {
  void operator()(mjModel* m) const noexcept { mj_deleteModel(m); }
};

/// A loaded chair model. Copies share the same read-only mjModel.
struct ChairModel {
  std::shared_ptr<const mjModel> model;  ///< Shared by every run on this model.
  /// The same model with the sensor stage disabled, for the physics steps whose sensor
  /// values nobody reads (sensors are outputs only: the state evolves identically).
  std::shared_ptr<const mjModel> model_without_sensors;
  ChairIds ids;
  control::PlatformParams platform;  ///< Derived from the compiled model.
  std::filesystem::path path;        ///< The MJCF it came from.
  int userdata_size = 0;             ///< mjData.userdata slots reserved for contact state.
  /// The occupant body's mass as the MJCF gives it, before any plant change [kg].
  double model_occupant_kg = 0.0;
};

/// Changes applied to the plant (not to the controller's nominal model); an absent value
/// keeps the model's.
struct PlantChanges {
  std::optional<double> occupant_kg;  ///< New occupant mass [kg].
  double mass_scale = 1.0;            ///< Factor on all body masses and inertias [-].
  double inertia_scale = 1.0;  ///< Factor on the rigid chassis bodies' rotational inertia [-].
  std::optional<double> wheel_damping_Nms;  ///< Drive-wheel hinge damping [N m s/rad].
  std::optional<double> floor_friction;     ///< Sliding friction of floor and drive wheels [-].
  int nuserdata = 0;                        ///< userdata slots for contact state.
  std::optional<double> timestep_s;         ///< Physics timestep [s].
  std::optional<mjtIntegrator> integrator;  ///< MuJoCo's integrator.
  std::string extra_world_xml;  ///< MJCF elements added to <worldbody> (ramps, obstacles).
};

/// Loads an MJCF file and resolves every required name. Throws std::runtime_error naming
/// the file and the MuJoCo error, or the missing element.
ChairModel load_chair_model(const std::filesystem::path& path, const PlantChanges& changes = {});

/// Rebuilds chair.model_without_sensors from chair.model (call after replacing the model).
void refresh_model_without_sensors(ChairModel& chair);

/// Puts d at qpos0 and lets the chair settle on its soft contacts for 0.5 s with zero
/// controls: the pose derive_platform() reads. d's kinematics are current on return.
void settle_standing(const mjModel* m, mjData* d);

/// Derives the dissertation's platform parameters from a compiled chair standing on the floor
/// (settle_standing()): masses from body_mass, yaw inertias
/// about the vertical, R and d from body positions in the floor plane along the heading, r
/// the wheel-centre height above the floor, I_w including armature.
control::PlatformParams derive_platform(const mjModel* m, const ChairIds& ids);

/// Resolves the names of ChairIds; throws std::runtime_error naming the missing element.
ChairIds resolve_ids(const mjModel* m, const std::string& file);

}  // namespace wheeltwin::model
