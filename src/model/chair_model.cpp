#include "wheeltwin/model/chair_model.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "wheeltwin/input/input_file.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/model/chair_geoms.hpp"
#include "wheeltwin/model/mujoco_handlers.hpp"

namespace wheeltwin::model {
namespace {

int need(const mjModel* m, mjtObj type, const char* name, const std::string& file) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) {
    throw input::SetupError(file, std::string("model has no ") + mju_type2Str(type) + " named '" +
                                      name + "' (required by the twin, see models/README.md)");
  }
  return id;
}

int sensor_adr(const mjModel* m, const char* name, const std::string& file) {
  return m->sensor_adr[need(m, mjOBJ_SENSOR, name, file)];
}

// inertia tensor of body b about its own CoM, in world coordinates
std::array<double, 9> world_inertia(const mjData* d, const mjModel* m, int b) {
  std::array<double, 9> out{};
  const double* R = d->ximat + 9 * b;
  const double* I = m->body_inertia + 3 * b;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (int k = 0; k < 3; ++k) s += R[3 * i + k] * I[k] * R[3 * j + k];
      out[3 * i + j] = s;
    }
  return out;
}

bool in_subtree(const mjModel* m, int b, int root) {
  while (b > 0) {
    if (b == root) return true;
    b = m->body_parentid[b];
  }
  return false;
}

// the model text with extra elements before its last </worldbody>, written next to the
// original (so relative asset paths still resolve), loaded, and removed again
mjModel* load_with_world_elements(const std::filesystem::path& path, const std::string& extra,
                                  char* error, int error_size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input::SetupError(path.string(), "cannot open model file");
  std::ostringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::size_t at = xml.rfind("</worldbody>");
  if (at == std::string::npos) throw input::SetupError(path.string(), "no </worldbody>");
  xml.insert(at, extra);
  static std::atomic<long> counter{0};
  const std::filesystem::path tmp =
      path.parent_path() / (".wheeltwin-" + std::to_string(::getpid()) + "-" +
                            std::to_string(counter++) + "-" + path.filename().string());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << xml;
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write composed model");
  }
  mjModel* m = mj_loadXML(tmp.string().c_str(), nullptr, error, error_size);
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  return m;
}

}  // namespace

ChairIds resolve_ids(const mjModel* m, const std::string& file) {
  ChairIds ids;
  ids.chassis_body = need(m, mjOBJ_BODY, "chassis", file);
  const int root = need(m, mjOBJ_JOINT, "root", file);
  if (m->jnt_type[root] != mjJNT_FREE) throw input::SetupError(file, "joint 'root' must be free");
  ids.root_qpos = m->jnt_qposadr[root];
  ids.root_qvel = m->jnt_dofadr[root];
  const char* side[2] = {"right", "left"};
  for (int i = 0; i < 2; ++i) {
    const std::string s = side[i];
    ids.wheel_body[i] = need(m, mjOBJ_BODY, ("wheel_" + s).c_str(), file);
    const int j = need(m, mjOBJ_JOINT, ("wheel_" + s + "_joint").c_str(), file);
    ids.wheel_qpos[i] = m->jnt_qposadr[j];
    ids.wheel_dof[i] = m->jnt_dofadr[j];
    ids.wheel_geom[i] = need(m, mjOBJ_GEOM, ("wheel_" + s + "_collision").c_str(), file);
    ids.motor[i] = need(m, mjOBJ_ACTUATOR, ("motor_" + s).c_str(), file);
    ids.enc_pos[i] = sensor_adr(m, ("enc_" + s + "_pos").c_str(), file);
    ids.enc_vel[i] = sensor_adr(m, ("enc_" + s + "_vel").c_str(), file);
    ids.caster_geom[i] = mj_name2id(m, mjOBJ_GEOM, ("caster_" + s + "_collision").c_str());
    ids.anti_tip_geom[i] = mj_name2id(m, mjOBJ_GEOM, ("anti_tip_" + s + "_collision").c_str());
  }
  ids.floor_geom = need(m, mjOBJ_GEOM, "floor", file);
  ids.occupant_body = need(m, mjOBJ_BODY, "occupant", file);
  ids.imu_accel = sensor_adr(m, "imu_accel", file);
  ids.imu_gyro = sensor_adr(m, "imu_gyro", file);
  ids.imu_quat = sensor_adr(m, "imu_quat", file);
  for (int i = 0; i < 4; ++i) {
    ids.range[i] = sensor_adr(m, ("range_" + std::to_string(i)).c_str(), file);
  }
  if (m->geom_type[ids.wheel_geom[0]] != mjGEOM_SPHERE ||
      m->geom_type[ids.wheel_geom[1]] != mjGEOM_SPHERE) {
    throw input::SetupError(file, "drive-wheel collision geoms must be spheres");
  }
  return ids;
}

void settle_standing(const mjModel* m, mjData* d) {
  mj_resetData(m, d);
  mj_forward(m, d);
  const long n = std::lround(0.5 / m->opt.timestep);
  for (long i = 0; i < n; ++i) mj_step(m, d);
  mj_forward(m, d);
}

control::PlatformParams derive_platform(const mjModel* m, const ChairIds& ids) {
  // the chair as it stands (the settled pitch moves the centre of mass ahead by its height
  // times the pitch, 0.2 % of d)
  mjData* d = mj_makeData(m);
  settle_standing(m, d);
  const double* p_P = d->xpos + 3 * ids.chassis_body;
  const double* R_P = d->xmat + 9 * ids.chassis_body;  // chassis axes in world (columns)

  control::PlatformParams p;
  const int wr = ids.wheel_body[0], wl = ids.wheel_body[1];
  p.m_w_kg = 0.5 * (m->body_mass[wr] + m->body_mass[wl]);

  // r: loaded rolling radius, the wheel-centre height above the floor, which is where the
  // tyre models put the patch and what odometry needs
  const double floor_z = d->geom_xpos[3 * ids.floor_geom + 2];
  p.r_m = 0.5 * (d->xpos[3 * wr + 2] + d->xpos[3 * wl + 2]) - floor_z;
  p.g_mps2 = -m->opt.gravity[2];

  // body: every body of the chair's subtree except the drive-wheel subtrees
  double m_c = 0.0, c[3] = {0, 0, 0};
  std::vector<int> body;
  for (int b = 1; b < m->nbody; ++b) {
    if (!in_subtree(m, b, ids.chassis_body) || in_subtree(m, b, wr) || in_subtree(m, b, wl))
      continue;
    body.push_back(b);
    m_c += m->body_mass[b];
    for (int k = 0; k < 3; ++k) c[k] += m->body_mass[b] * d->xipos[3 * b + k];
  }
  for (double& ck : c) ck /= m_c;
  p.m_kg = m_c + 2.0 * p.m_w_kg;

  // d: body CoM ahead of P along the heading (the chassis x axis in the floor plane); R: half
  // the wheel-centre distance across it
  const double hn = std::hypot(R_P[0], R_P[3]);
  const double heading[2] = {R_P[0] / hn, R_P[3] / hn};
  auto ahead = [&](const double* v) {
    return (v[0] - p_P[0]) * heading[0] + (v[1] - p_P[1]) * heading[1];
  };
  auto across = [&](const double* v) {
    return -(v[0] - p_P[0]) * heading[1] + (v[1] - p_P[1]) * heading[0];
  };
  p.d_m = ahead(c);
  p.R_m = 0.5 * std::abs(across(d->xipos + 3 * wr) - across(d->xipos + 3 * wl));

  // I_c: yaw inertia of the body about C; I_m and I_w: the wheel about a diameter / its axle
  double I_c = 0.0;
  for (int b : body) {
    const auto Iw = world_inertia(d, m, b);
    const double dx = d->xipos[3 * b] - c[0], dy = d->xipos[3 * b + 1] - c[1];
    I_c += Iw[8] + m->body_mass[b] * (dx * dx + dy * dy);
  }
  const auto Iwheel = world_inertia(d, m, wr);
  const double I_m = Iwheel[8];
  p.I_w_kgm2 = Iwheel[4] + m->dof_armature[ids.wheel_dof[0]];
  p.I_kgm2 = I_c + 2.0 * I_m + 2.0 * p.m_w_kg * (p.d_m * p.d_m + p.R_m * p.R_m);

  // load transfer: the whole chair's centre-of-mass height above the floor, and the casters'
  // contacts (below their wheel centres) ahead of P
  const int root = m->body_rootid[ids.chassis_body];
  p.h_cg_m = d->subtree_com[3 * root + 2] - floor_z;
  double caster_ahead = 0.0;
  int casters = 0;
  for (const char* name : {"caster_right_wheel", "caster_left_wheel"}) {
    const int b = mj_name2id(m, mjOBJ_BODY, name);
    if (b < 0) continue;
    caster_ahead += ahead(d->xpos + 3 * b);
    ++casters;
  }
  p.wheelbase_m = casters > 0 ? caster_ahead / casters : 0.0;
  mj_deleteData(d);
  return p;
}

void refresh_model_without_sensors(ChairModel& chair) {
  mjModel* quiet = mj_copyModel(nullptr, chair.model.get());
  if (!quiet) throw std::runtime_error(chair.path.string() + ": mj_copyModel failed");
  quiet->opt.disableflags |= mjDSBL_SENSOR;
  chair.model_without_sensors = std::shared_ptr<const mjModel>(quiet, ModelDeleter{});
}

ChairModel load_chair_model(const std::filesystem::path& path, const PlantChanges& changes) {
  install_mujoco_handlers();
  // a directory, device or FIFO would hang or fill memory in MuJoCo's parser
  if (const std::string bad = input::regular_file_problem(path, input::kMaxModelBytes);
      !bad.empty()) {
    throw input::SetupError(path.string(), bad);
  }
  char error[1000] = "";
  mjModel* raw = nullptr;
  if (changes.extra_world_xml.empty()) {
    raw = mj_loadXML(path.string().c_str(), nullptr, error, sizeof(error));
  } else {
    raw = load_with_world_elements(path, changes.extra_world_xml, error, sizeof(error));
  }
  if (!raw) throw input::SetupError(path.string(), std::string("cannot load model: ") + error);
  std::unique_ptr<mjModel, ModelDeleter> m(raw);
  ChairModel out;
  out.path = path;
  out.ids = resolve_ids(m.get(), path.string());
  enable_obstacle_contacts(m.get(), out.ids);

  // plant changes: masses first, then constants that depend on them
  out.model_occupant_kg = m->body_mass[out.ids.occupant_body];
  if (changes.occupant_kg) {
    const int b = out.ids.occupant_body;
    const double k = *changes.occupant_kg / m->body_mass[b];
    m->body_mass[b] *= k;
    for (int i = 0; i < 3; ++i) m->body_inertia[3 * b + i] *= k;
  }
  if (changes.mass_scale != 1.0) {
    for (int b = 1; b < m->nbody; ++b) {
      m->body_mass[b] *= changes.mass_scale;
      for (int i = 0; i < 3; ++i) m->body_inertia[3 * b + i] *= changes.mass_scale;
    }
  }
  if (changes.inertia_scale != 1.0) {
    // the bodies welded to the chassis: no joint of their own on the way up to the root
    for (int b = 1; b < m->nbody; ++b) {
      int a = b;
      while (a > 0 && a != out.ids.chassis_body && m->body_jntnum[a] == 0) a = m->body_parentid[a];
      if (a != out.ids.chassis_body) continue;
      for (int i = 0; i < 3; ++i) m->body_inertia[3 * b + i] *= changes.inertia_scale;
    }
  }
  if (changes.wheel_damping_Nms) {
    for (int dof : out.ids.wheel_dof) m->dof_damping[dof] = *changes.wheel_damping_Nms;
  }
  if (changes.floor_friction) {
    m->geom_friction[3 * out.ids.floor_geom] = *changes.floor_friction;
    for (int g : out.ids.wheel_geom) m->geom_friction[3 * g] = *changes.floor_friction;
  }
  if (changes.timestep_s) m->opt.timestep = *changes.timestep_s;
  if (changes.integrator) m->opt.integrator = *changes.integrator;
  if (changes.nuserdata > m->nuserdata) m->nuserdata = changes.nuserdata;
  out.userdata_size = m->nuserdata;
  {
    mjData* d = mj_makeData(m.get());
    mj_setConst(m.get(), d);
    mj_deleteData(d);
  }
  out.platform = derive_platform(m.get(), out.ids);
  out.model = std::shared_ptr<const mjModel>(m.release(), ModelDeleter{});
  refresh_model_without_sensors(out);
  return out;
}

}  // namespace wheeltwin::model
