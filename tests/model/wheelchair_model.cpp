#include "wheelchair_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wheeltwin::model_test {

std::string wheelchair_path() {
  return std::string(WHEELTWIN_MODEL_DIR) + "/wheelchair.xml";
}

ModelPtr load_wheelchair(std::string& error) {
  char message[1024] = "";
  ModelPtr m(mj_loadXML(wheelchair_path().c_str(), nullptr, message, sizeof(message)));
  error = message;
  return m;
}

int id_of(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw std::runtime_error(std::string("wheelchair.xml: no object named ") + name);
  return id;
}

int qpos_of(const mjModel* m, const char* joint) {
  return m->jnt_qposadr[id_of(m, mjOBJ_JOINT, joint)];
}

int qvel_of(const mjModel* m, const char* joint) {
  return m->jnt_dofadr[id_of(m, mjOBJ_JOINT, joint)];
}

int sensor_adr(const mjModel* m, const char* sensor) {
  return m->sensor_adr[id_of(m, mjOBJ_SENSOR, sensor)];
}

double chassis_yaw_rad(const mjModel* m, const mjData* d) {
  // yaw of the quaternion (w, x, y, z) of the free joint
  const mjtNum* q = d->qpos + qpos_of(m, "root") + 3;
  return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}

double wrap_angle_rad(double a) {
  const double w = std::remainder(a, 2.0 * std::numbers::pi);
  return w <= -std::numbers::pi ? w + 2.0 * std::numbers::pi : w;
}

}  // namespace wheeltwin::model_test
