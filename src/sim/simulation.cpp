#include "wheeltwin/sim/simulation.hpp"

#include <cmath>
#include <stdexcept>

namespace wheeltwin::sim {
namespace {

bool all_finite(const mjtNum* v, int n) noexcept {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

const char* warning_name(int w) noexcept {
  switch (w) {
    case mjWARN_INERTIA:
      return "mjWARN_INERTIA: singular inertia matrix";
    case mjWARN_CONTACTFULL:
      return "mjWARN_CONTACTFULL: too many contacts";
    case mjWARN_CNSTRFULL:
      return "mjWARN_CNSTRFULL: too many constraints";
    case mjWARN_BADQPOS:
      return "mjWARN_BADQPOS: bad number in qpos";
    case mjWARN_BADQVEL:
      return "mjWARN_BADQVEL: bad number in qvel";
    case mjWARN_BADQACC:
      return "mjWARN_BADQACC: bad number in qacc";
    case mjWARN_BADCTRL:
      return "mjWARN_BADCTRL: bad number in ctrl";
    default:
      return "MuJoCo warning";
  }
}

}  // namespace

Simulation::Simulation(const model::ChairModel& chair,
                       std::unique_ptr<contact::ContactModel> contact,
                       const PhysicsSettings& settings)
    : chair_(chair),
      m_(chair.model.get()),
      m_without_sensors_(chair.model_without_sensors ? chair.model_without_sensors.get()
                                                     : chair.model.get()),
      d_(nullptr),
      contact_(std::move(contact)),
      settings_(settings) {
  if (contact_->state_size() > m_->nuserdata) {
    throw std::runtime_error("contact model '" + std::string(contact_->name()) + "' needs " +
                             std::to_string(contact_->state_size()) +
                             " userdata slots, model has " + std::to_string(m_->nuserdata));
  }
  d_ = mj_makeData(m_);
  if (!d_) throw std::runtime_error("mj_makeData failed");
  for (int b = 0; b < m_->nbody; ++b) {
    const char* name = mj_id2name(m_, mjOBJ_BODY, b);
    if (m_->body_mocapid[b] < 0 || m_->nuser_body < 1 || !name ||
        std::string(name).rfind("obstacle_", 0) != 0)
      continue;
    appearing_.push_back({b, m_->body_mocapid[b], m_->body_user[b * m_->nuser_body]});
  }
}

Simulation::~Simulation() {
  mj_deleteData(d_);
}

StepCheck Simulation::reset(double x_m, double y_m, double heading_rad) noexcept {
  mj_resetData(m_, d_);
  settling_ = true;
  place_appearing();
  mjtNum* q = d_->qpos + chair_.ids.root_qpos;
  q[0] = x_m;
  q[1] = y_m;
  q[3] = std::cos(0.5 * heading_rad);
  q[4] = 0.0;
  q[5] = 0.0;
  q[6] = std::sin(0.5 * heading_rad);
  mj_forward(m_, d_);
  contact_->reset(m_, d_);
  for (int w = 0; w < mjNWARNING; ++w) warnings_seen_[w] = d_->warning[w].number;
  start_heading_rad_ = heading_rad;

  // settle with zero torque so that the contacts carry the chair at t = 0
  const long n = std::lround(settings_.settle_s / m_->opt.timestep);
  for (long i = 0; i < n; ++i) {
    const StepCheck c = step(0.0, 0.0);
    if (!c.ok) {
      settling_ = false;
      return c;
    }
  }
  t_s_ = 0.0;
  step_count_ = 0;
  settling_ = false;
  place_appearing();
  sensors_.reset(m_, d_, chair_.ids);
  return {};
}

void Simulation::set_motion(const StartMotion& motion) noexcept {
  // the free joint: linear velocity of P in the world, angular velocity in the chassis frame
  mjtNum* v = d_->qvel + chair_.ids.root_qvel;
  const double* R = d_->xmat + 9 * chair_.ids.chassis_body;
  for (int i = 0; i < 3; ++i) v[i] = motion.v_mps * R[3 * i];
  v[3] = 0.0;
  v[4] = 0.0;
  v[5] = motion.w_radps;
  for (int i = 0; i < 2; ++i) d_->qvel[chair_.ids.wheel_dof[i]] = motion.wheel_radps[i];
  mj_forward(m_, d_);
  sensors_.reset(m_, d_, chair_.ids);
}

void Simulation::configure_sensors(const scenario::SensorSpec& spec, std::uint64_t seed) {
  sensors_.configure(spec, m_, chair_.ids, seed);
}

void Simulation::place_appearing() noexcept {
  // hidden above their place until appear_s, then in place (settling counts as hidden)
  for (const Appearing& a : appearing_) {
    const bool shown = !settling_ && t_s_ >= a.appear_s - 1e-9;
    mjtNum* p = d_->mocap_pos + 3 * a.mocap;
    mju_copy3(p, m_->body_pos + 3 * a.body);
    if (!shown) p[2] += kHiddenLift_m;
  }
}

StepCheck Simulation::step(double tau_r_Nm, double tau_l_Nm, bool sensors) noexcept {
  const long step = step_count_;
  const bool chain = !settling_ && sensors_.needs_sensor_stage(step);
  const mjModel* m = sensors || chain ? m_ : m_without_sensors_;
  // step1: kinematics, collisions, velocities, position and velocity sensors
  mj_step1(m, d_);
  d_->ctrl[chair_.ids.motor[0]] = tau_r_Nm;
  d_->ctrl[chair_.ids.motor[1]] = tau_l_Nm;

  // contact hook: tyre forces into qfrc_applied, then the solve and integration
  mju_zero(d_->qfrc_applied, m_->nv);
  contact_->apply(m, d_);
  mj_step2(m, d_);
  contact_->after_step(m, d_);
  if (!settling_) sensors_.after_step(m_, d_, chair_.ids, step);
  ++step_count_;
  t_s_ = static_cast<double>(step_count_) * m_->opt.timestep;
  if (!appearing_.empty()) place_appearing();

  // divergence: MuJoCo resets bad states itself; its warning counters tell us it did
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d_->warning[w].number != warnings_seen_[w]) {
      warnings_seen_[w] = d_->warning[w].number;
      if (w == mjWARN_BADQPOS || w == mjWARN_BADQVEL || w == mjWARN_BADQACC ||
          w == mjWARN_BADCTRL || w == mjWARN_INERTIA) {
        return {false, warning_name(w)};
      }
    }
  }
  if (!all_finite(d_->qpos, m_->nq)) return {false, "non-finite qpos"};
  if (!all_finite(d_->qvel, m_->nv)) return {false, "non-finite qvel"};
  return {};
}

}  // namespace wheeltwin::sim
