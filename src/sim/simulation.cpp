#include "wheeltwin/sim/simulation.hpp"

#include <algorithm>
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

StepCheck Simulation::set_motion(const StartMotion& motion) noexcept {
  // the free joint: linear velocity of P in the world, angular velocity in the chassis frame
  mjtNum* v = d_->qvel + chair_.ids.root_qvel;
  auto hold = [&](double v_mps, double w_radps) {
    // P's forward speed and yaw rate; its lateral and vertical drift and the pitch and roll
    // rates stay
    const double* R = d_->xmat + 9 * chair_.ids.chassis_body;
    double along = 0.0;
    for (int k = 0; k < 3; ++k) along += v[k] * R[3 * k];
    for (int k = 0; k < 3; ++k) v[k] += (v_mps - along) * R[3 * k];
    v[5] = w_radps;
  };
  const std::size_t periods =
      std::min({motion.warmup_v_mps.size(), motion.warmup_w_radps.size(),
                motion.warmup_torque_r_Nm.size(), motion.warmup_torque_l_Nm.size()});
  const mjtNum* q = d_->qpos + chair_.ids.root_qpos;
  const double x0 = q[0], y0 = q[1], h0 = heading_rad();
  if (periods) place(motion.warmup_pose[0], motion.warmup_pose[1], motion.warmup_pose[2]);
  const double v_first = periods ? motion.warmup_v_mps[0] : motion.v_mps;
  const double w_first = periods ? motion.warmup_w_radps[0] : motion.w_radps;
  v[3] = 0.0;
  v[4] = 0.0;
  hold(v_first, w_first);
  const double r_m = chair_.platform.r_m, half_track_m = chair_.platform.R_m;
  for (int i = 0; i < 2; ++i) {
    d_->qvel[chair_.ids.wheel_dof[i]] =
        periods ? (v_first + (i == 0 ? 1 : -1) * half_track_m * w_first) / r_m
                : motion.wheel_radps[i];
  }
  align_casters(v_first, w_first);
  mj_forward(m_, d_);

  // warm-up: the logged motion held on the chassis, the wheels, casters and bristles free
  if (periods > 0) {
    const long steps = std::max(1L, std::lround(motion.warmup_period_s / m_->opt.timestep));
    settling_ = true;
    for (std::size_t k = 0; k < periods; ++k) {
      const double v1 = k + 1 < periods ? motion.warmup_v_mps[k + 1] : motion.v_mps;
      const double w1 = k + 1 < periods ? motion.warmup_w_radps[k + 1] : motion.w_radps;
      for (long i = 0; i < steps; ++i) {
        const StepCheck c = step(motion.warmup_torque_r_Nm[k], motion.warmup_torque_l_Nm[k], false);
        if (!c.ok) {
          settling_ = false;
          return c;
        }
        const double f = static_cast<double>(i + 1) / static_cast<double>(steps);
        hold(motion.warmup_v_mps[k] + f * (v1 - motion.warmup_v_mps[k]),
             motion.warmup_w_radps[k] + f * (w1 - motion.warmup_w_radps[k]));
      }
    }
    settling_ = false;
    hold(motion.v_mps, motion.w_radps);
    place(x0, y0, h0);
    t_s_ = 0.0;
    step_count_ = 0;
    place_appearing();
  }
  sensors_.reset(m_, d_, chair_.ids);
  return {};
}

double Simulation::heading_rad() const noexcept {
  const double* R = d_->xmat + 9 * chair_.ids.chassis_body;
  return std::atan2(R[3], R[0]);
}

void Simulation::place(double x_m, double y_m, double heading_to_rad) noexcept {
  mjtNum* q = d_->qpos + chair_.ids.root_qpos;
  mjtNum* v = d_->qvel + chair_.ids.root_qvel;
  const double dh = heading_to_rad - heading_rad();
  const mjtNum turn[4] = {std::cos(0.5 * dh), 0.0, 0.0, std::sin(0.5 * dh)};
  mjtNum turned[4];
  mju_mulQuat(turned, turn, q + 3);
  mju_normalize4(turned);
  mju_copy4(q + 3, turned);
  q[0] = x_m;
  q[1] = y_m;
  const double c = std::cos(dh), s = std::sin(dh), vx = v[0], vy = v[1];
  v[0] = c * vx - s * vy;
  v[1] = s * vx + c * vy;
  mj_forward(m_, d_);
}

void Simulation::align_casters(double v_mps, double w_radps) noexcept {
  // each swivel caster trailing its pivot's velocity and rolling with it, as in a steady
  // motion: the wheel's contact moves along the wheel's heading, so the fork angle phi from
  // the pivot's velocity direction alpha is phi = alpha - asin(w trail / |v_pivot|) and the
  // wheel spins at |v_pivot| cos(alpha - phi) / radius
  static constexpr const char* kJoints[2][2] = {{"caster_right_swivel", "caster_right_spin"},
                                                {"caster_left_swivel", "caster_left_spin"}};
  for (int c = 0; c < 2; ++c) {
    const int swivel = mj_name2id(m_, mjOBJ_JOINT, kJoints[c][0]);
    const int spin = mj_name2id(m_, mjOBJ_JOINT, kJoints[c][1]);
    const int geom = chair_.ids.caster_geom[c];
    if (swivel < 0 || spin < 0 || geom < 0) continue;
    const int fork = m_->jnt_bodyid[swivel];
    const int wheel = m_->jnt_bodyid[spin];
    if (m_->body_parentid[fork] != chair_.ids.chassis_body || m_->body_parentid[wheel] != fork)
      continue;
    const double* pivot = m_->body_pos + 3 * fork;  // in the chassis frame
    const double trail_m = -m_->body_pos[3 * wheel];
    const double radius_m = m_->geom_size[3 * geom];
    const double vx = v_mps - w_radps * pivot[1], vy = w_radps * pivot[0];
    const double speed = std::hypot(vx, vy);
    if (speed < 1e-3 || std::abs(w_radps * trail_m) >= speed || radius_m <= 0.0) continue;
    const double alpha = std::atan2(vy, vx);
    const double phi = alpha - std::asin(w_radps * trail_m / speed);
    d_->qpos[m_->jnt_qposadr[swivel]] = phi;
    d_->qvel[m_->jnt_dofadr[swivel]] = 0.0;
    d_->qvel[m_->jnt_dofadr[spin]] = speed * std::cos(alpha - phi) / radius_m;
  }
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
