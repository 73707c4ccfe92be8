#include "wheeltwin/control/c_api.h"

#include <new>
#include <string>
#include <vector>

#include "wheeltwin/control/control_loop.hpp"

using wheeltwin::control::Command;
using wheeltwin::control::ControlLoop;
using wheeltwin::control::EstimatorKind;
using wheeltwin::control::GainSet;
using wheeltwin::control::LoopConfig;
using wheeltwin::control::Measurements;
using wheeltwin::control::Oracle;
using wheeltwin::control::Reference;
using wheeltwin::control::StateSource;
using wheeltwin::control::Status;

struct wt_controller {
  ControlLoop loop;
  std::vector<std::string> gain_names;  // owns the names the GainSet views
};

namespace {

template <int N>
Eigen::Matrix<double, N, 1> vec(const double (&a)[N]) {
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(a);
}

}  // namespace

extern "C" {

wt_controller* wt_controller_create(const wt_config* config, int* status) {
  auto fail = [status](Status s) -> wt_controller* {
    if (status) *status = static_cast<int>(s);
    return nullptr;
  };
  if (!config || !config->law || config->n_gains < 0 ||
      config->n_gains > static_cast<int>(GainSet::kCapacity) ||
      (config->n_gains > 0 && (!config->gain_names || !config->gain_values))) {
    return fail(Status::kInvalidParameter);
  }
  auto* c = new (std::nothrow) wt_controller;
  if (!c) return fail(Status::kInvalidParameter);
  try {
    LoopConfig lc;
    const wt_platform& p = config->platform;
    lc.platform = {p.m_kg, p.m_w_kg, p.I_kgm2, p.I_w_kgm2, p.R_m,
                   p.r_m,  p.d_m,    p.g_mps2, p.h_cg_m,   p.wheelbase_m};
    if (config->estimator != 0 && config->estimator != 1) {
      delete c;
      return fail(Status::kInvalidParameter);
    }
    lc.estimator = config->estimator == 1 ? EstimatorKind::kEkf : EstimatorKind::kChain;
    if (config->traction_off != 0 && config->traction_off != 1) {
      delete c;
      return fail(Status::kInvalidParameter);
    }
    lc.traction.enabled = config->traction_off == 0;
    lc.rate_hz = config->rate_hz;
    lc.torque_limit_Nm = config->torque_limit_Nm;
    lc.torque_rate_limit_Nmps = config->torque_rate_limit_Nmps;
    lc.max_input_age_s = config->max_input_age_s;
    lc.state_source = config->use_oracle ? StateSource::kOracle : StateSource::kEstimated;
    c->gain_names.reserve(static_cast<std::size_t>(config->n_gains));
    GainSet gains;
    for (int i = 0; i < config->n_gains; ++i) {
      if (!config->gain_names[i]) {
        delete c;
        return fail(Status::kInvalidParameter);
      }
      c->gain_names.emplace_back(config->gain_names[i]);
      gains.set(c->gain_names.back(), config->gain_values[i]);
    }
    const Status s = c->loop.configure(lc, config->law, gains);
    if (status) *status = static_cast<int>(s);
    if (s != Status::kOk) {
      delete c;
      return nullptr;
    }
    return c;
  } catch (...) {
    delete c;
    return fail(Status::kInvalidParameter);
  }
}

int wt_controller_reset(wt_controller* c, const double start_pose_P[3], double t_s) {
  if (!c || !start_pose_P) return static_cast<int>(Status::kInvalidParameter);
  const Eigen::Vector3d pose(start_pose_P[0], start_pose_P[1], start_pose_P[2]);
  return static_cast<int>(c->loop.reset(pose, t_s));
}

wt_command wt_controller_step(wt_controller* c, const wt_measurements* meas,
                              const wt_oracle* oracle, const wt_reference* ref) {
  wt_command out{{0.0, 0.0}, static_cast<int>(Status::kNotReady)};
  if (!c || !meas || !ref) return out;
  Measurements m;
  m.t_s = meas->t_s;
  m.wheel_angle_rad = vec(meas->wheel_angle_rad);
  m.wheel_speed_radps = vec(meas->wheel_speed_radps);
  m.accel_body_mps2 = vec(meas->accel_body_mps2);
  m.gyro_body_radps = vec(meas->gyro_body_radps);
  m.rpy_rad = vec(meas->rpy_rad);
  m.range_m = vec(meas->range_m);
  Reference r;
  r.pose = vec(ref->pose);
  r.eta = vec(ref->eta);
  r.eta_dot = vec(ref->eta_dot);
  r.eta_ddot = vec(ref->eta_ddot);
  Oracle o;
  if (oracle) {
    o.pose_P = vec(oracle->pose_P);
    o.eta = vec(oracle->eta);
    o.bristle_m = vec(oracle->bristle_m);
    o.normal_load_N = vec(oracle->normal_load_N);
    o.theta = vec(oracle->theta);
  }
  const Command cmd = c->loop.step(m, oracle ? &o : nullptr, r);
  out.torque_Nm[0] = cmd.torque_Nm.x();
  out.torque_Nm[1] = cmd.torque_Nm.y();
  out.status = static_cast<int>(cmd.status);
  return out;
}

int wt_abi_version(void) {
  return WT_ABI_VERSION;
}

int wt_controller_estimate(const wt_controller* c, wt_estimate* out) {
  if (!c || !out || !c->loop.ekf()) return static_cast<int>(Status::kInvalidParameter);
  const wheeltwin::control::SlipEkfEstimate& e = c->loop.ekf()->estimate();
  auto pair = [](const Eigen::Vector2d& v, double(&a)[2]) {
    a[0] = v.x();
    a[1] = v.y();
  };
  out->v_mps = e.v_mps;
  out->w_radps = e.w_radps;
  pair(e.slip_speed_mps, out->slip_speed_mps);
  pair(e.bristle_m, out->bristle_m);
  pair(e.normal_load_N, out->normal_load_N);
  out->theta = e.theta;
  out->gyro_bias_radps = e.gyro_bias_radps;
  pair(e.accel_bias_mps2, out->accel_bias_mps2);
  out->v_var = e.v_var;
  out->w_var = e.w_var;
  pair(e.slip_speed_var, out->slip_speed_var);
  pair(e.bristle_var, out->bristle_var);
  pair(e.normal_load_var, out->normal_load_var);
  out->theta_var = e.theta_var;
  out->friction_use = e.friction_use;
  out->theta_updated = e.theta_updated ? 1 : 0;
  return static_cast<int>(Status::kOk);
}

const char* wt_status_string(int status) {
  return wheeltwin::control::to_string(static_cast<Status>(status));
}

void wt_controller_destroy(wt_controller* c) {
  delete c;
}

}  // extern "C"
