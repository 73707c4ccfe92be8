// Shared closed-loop harness for the dynamic-law tests: one reference case on a reduced
// plant, with the metrics the tests pin (errors after settling, chattering, Lyapunov).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/models/example_platform.hpp"
#include "wheeltwin/control/models/plant_simulator.hpp"
#include "wheeltwin/control/tracking_error.hpp"
#include "wheeltwin/control/trajectory/reference_trajectory.hpp"

namespace wheeltwin::testing {

namespace ctl = wheeltwin::control;

struct CaseSetup {
  std::string law;
  ctl::GainSet gains{};
  ctl::models::PlantOptions plant{};
  Eigen::Vector3d start_P = Eigen::Vector3d::Zero();
  double duration_s = 20.0;
  double settle_s = 6.0;           // metrics below are taken from this time on
  double torque_limit_Nm = 200.0;  // generous: the dissertation's cases are unsaturated
  ctl::StateSource source = ctl::StateSource::kOracle;
  ctl::SlipEstimatorConfig slip_estimator{};  // estimated states of slip laws
  // the laws as the dissertation designed them: the traction stage (its caps and tip guard
  // act on these reduced-plant cases' large torques) has its own tests, test_traction_stage
  bool traction = false;
};

// torque increments below this are numerical noise, not chattering [N m]
inline constexpr double kChatterStep_Nm = 1e-3;

struct CaseResult {
  double max_position_error_m = 0.0;  // |P - P_r| after settle_s
  double max_heading_error_deg = 0.0;
  double final_position_error_m = 0.0;
  double max_abs_torque_Nm = 0.0;       // over the whole run
  double torque_reversals_per_s = 0.0;  // sign changes of the torque increment per wheel
  double max_lyapunov_rise = 0.0;       // largest V(k+1) - V(k) over the run
  double V_start = 0.0, V_end = 0.0;
  int error_steps = 0;
  std::vector<double> V;
};

inline CaseResult run_case(const CaseSetup& c, const ctl::ReferenceTrajectory& ref) {
  CaseResult r;
  ctl::LoopConfig cfg;
  cfg.platform = ctl::models::example_platform();
  cfg.torque_limit_Nm = c.torque_limit_Nm;
  cfg.torque_rate_limit_Nmps = 1e6;
  cfg.state_source = c.source;
  cfg.slip_estimator = c.slip_estimator;
  cfg.traction.enabled = c.traction;
  ctl::ControlLoop loop;
  if (loop.configure(cfg, c.law, c.gains) != ctl::Status::kOk) {
    r.error_steps = -1;
    return r;
  }
  ctl::models::PlantSimulator plant(cfg.platform, c.plant);
  plant.reset(c.start_P);
  loop.reset(c.start_P, 0.0);
  Eigen::Vector2d last_tau = Eigen::Vector2d::Zero(), last_inc = Eigen::Vector2d::Zero();
  int reversals = 0;
  const auto on_step = [&](double t, const ctl::Reference& rf, const ctl::Command& cmd,
                           const ctl::models::PlantSimulator& p) {
    const double V = loop.law()->lyapunov();
    if (!r.V.empty()) r.max_lyapunov_rise = std::max(r.max_lyapunov_rise, V - r.V.back());
    r.V.push_back(V);
    r.max_abs_torque_Nm = std::max(r.max_abs_torque_Nm, cmd.torque_Nm.cwiseAbs().maxCoeff());
    const double pos = (p.pose_P().head<2>() - rf.pose.head<2>()).norm();
    const double head = std::abs(ctl::wrap_angle(p.pose_P().z() - rf.pose.z())) * 180.0 / M_PI;
    const Eigen::Vector2d inc = cmd.torque_Nm - last_tau;
    if (t >= c.settle_s) {
      r.max_position_error_m = std::max(r.max_position_error_m, pos);
      r.max_heading_error_deg = std::max(r.max_heading_error_deg, head);
      for (int i = 0; i < 2; ++i) {
        if (std::abs(inc[i]) > kChatterStep_Nm && inc[i] * last_inc[i] < 0.0) ++reversals;
      }
    }
    for (int i = 0; i < 2; ++i) {
      if (std::abs(inc[i]) > kChatterStep_Nm) last_inc[i] = inc[i];
    }
    last_tau = cmd.torque_Nm;
    r.final_position_error_m = pos;
  };
  const ctl::models::ClosedLoopResult res =
      ctl::models::run_closed_loop(loop, ref, plant, c.duration_s, on_step);
  r.error_steps = res.error_steps;
  r.torque_reversals_per_s = 0.5 * reversals / (c.duration_s - c.settle_s);
  r.V_start = r.V.empty() ? 0.0 : r.V.front();
  r.V_end = r.V.empty() ? 0.0 : r.V.back();
  return r;
}

// the dissertation's T4.1 reference: x = 3 sin(pi t/8 + pi/2), y = 3 sin(pi t/8)
inline ctl::LissajousTrajectory t41_reference() {
  ctl::LissajousTrajectory::Params p;
  p.A_m = 3.0;
  p.a_radps = M_PI / 8.0;
  p.p_rad = M_PI / 2.0;
  p.B_m = 3.0;
  p.b_radps = M_PI / 8.0;
  return ctl::LissajousTrajectory(p);
}

// T5.1 / T6.1: v_r = 1.5 m/s, w_r = 1 rad/s from the origin
inline ctl::ConstantSpeedTrajectory t51_reference() {
  return ctl::ConstantSpeedTrajectory({0.0, 0.0, 0.0}, 1.5, 1.0);
}

// T5.1 / T6.1 set-up: start (3, 0, pi), theta = 2 on both wheels, thresholds from t = 8 s,
// torque limit 1000 N m (the dissertation reports torques up to about 1000 N m)
inline CaseSetup t51_setup(const char* law) {
  CaseSetup c;
  c.law = law;
  c.start_P = {3.0, 0.0, M_PI};
  c.plant.kind = ctl::models::PlantKind::kSlip;
  c.plant.theta = {2.0, 2.0};
  c.duration_s = 16.0;
  c.settle_s = 8.0;
  c.torque_limit_Nm = 1000.0;
  return c;
}

}  // namespace wheeltwin::testing
