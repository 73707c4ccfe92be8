// Test support for models/wheelchair.xml: loading through the plain MuJoCo C API, name
// look-ups, and small kinematic read-outs shared by the model tests.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace wheeltwin::model_test {

/// Owning handles for mjModel and mjData (freed with mj_deleteModel / mj_deleteData).
struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Absolute path of models/wheelchair.xml in the source tree.
std::string wheelchair_path();

/// Loads models/wheelchair.xml. Returns null and writes MuJoCo's message to `error` on failure.
ModelPtr load_wheelchair(std::string& error);

/// Id of the named object of the given type; throws std::runtime_error naming the object when
/// the model lacks it.
int id_of(const mjModel* m, mjtObj type, const char* name);

/// Address in qpos / qvel of the named joint's first coordinate; throws like id_of.
int qpos_of(const mjModel* m, const char* joint);
int qvel_of(const mjModel* m, const char* joint);

/// First sensordata address of the named sensor; throws like id_of.
int sensor_adr(const mjModel* m, const char* sensor);

/// Heading (yaw about world z) of the chassis [rad], from its free-joint quaternion.
double chassis_yaw_rad(const mjModel* m, const mjData* d);

/// Wraps an angle to (-pi, pi] [rad].
double wrap_angle_rad(double a);

}  // namespace wheeltwin::model_test
