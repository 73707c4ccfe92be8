#include "wheeltwin/sim/twin_loop.hpp"

#include <algorithm>
#include <cmath>

#include "wheeltwin/control/tracking_error.hpp"
#include "wheeltwin/model/chassis_state.hpp"

namespace wheeltwin::sim {
namespace {

Eigen::Vector3d ahead(const Eigen::Vector3d& pose_P, double d_m) {
  return {pose_P.x() + d_m * std::cos(pose_P.z()), pose_P.y() + d_m * std::sin(pose_P.z()),
          pose_P.z()};
}

// the library's ControlLoop on the twin's sensors: the torque of a period is held over it
class LibraryDriver final : public TwinDriver {
 public:
  LibraryDriver(const Simulation& sim, control::ControlLoop& controller) noexcept
      : sim_(sim), controller_(controller) {}
  void start(const control::Oracle& truth) noexcept override {
    controller_.reset(truth.pose_P, 0.0);
  }
  control::Status control(double t_s, const control::Oracle& truth, const control::Reference& ref,
                          const char**) noexcept override {
    const control::Measurements meas = sim_.measurements(t_s);
    cmd_ = controller_.step(meas, &truth, ref);
    return cmd_.status;
  }
  Eigen::Vector2d begin_step() noexcept override { return cmd_.torque_Nm; }
  void estimate(EstimateSample* out) const noexcept override {
    const control::SlipEkf* ekf = controller_.ekf();
    out->present = ekf != nullptr;
    if (!ekf) return;
    const control::SlipEkfEstimate& e = ekf->estimate();
    out->pose_P = controller_.state().pose_P;
    out->eta = {e.v_mps, e.w_radps};
    out->normal_load_N = e.normal_load_N;
    out->slip_mps = e.slip_speed_mps;
    out->theta = e.theta;
    out->theta_sigma = std::sqrt(std::max(0.0, e.theta_var));
  }
  const control::TractionStage* traction() const noexcept override {
    return controller_.traction().enabled() ? &controller_.traction() : nullptr;
  }

 private:
  const Simulation& sim_;
  control::ControlLoop& controller_;
  control::Command cmd_{};
};

}  // namespace

control::Oracle make_oracle(const Simulation& sim) noexcept {
  return make_oracle(sim, sim.contact().wheels(sim.model(), sim.data()));
}

control::Oracle make_oracle(const Simulation& sim, const contact::WheelContact& w) noexcept {
  const model::ChassisState s = model::chassis_state(sim.model(), sim.data(), sim.chair().ids);
  control::Oracle o;
  o.pose_P = {s.x_m, s.y_m, s.heading_rad};
  o.eta = {s.v_mps, s.w_radps};
  o.bristle_m = {w.bristle_m[0], w.bristle_m[1]};
  o.normal_load_N = {w.normal_load_N[0], w.normal_load_N[1]};
  o.theta = {w.theta[0], w.theta[1]};
  return o;
}

TwinResult run_twin(Simulation& sim, control::ControlLoop& controller,
                    const control::ReferenceTrajectory& reference, const TwinSchedule& schedule,
                    SampleSink& sink, const TwinObservers& observers) noexcept {
  LibraryDriver driver(sim, controller);
  return run_twin(sim, driver, reference, schedule, sink, observers);
}

TwinResult run_twin(Simulation& sim, TwinDriver& driver,
                    const control::ReferenceTrajectory& reference, const TwinSchedule& schedule,
                    SampleSink& sink, const TwinObservers& observers) noexcept {
  TwinResult result;
  const mjModel* m = sim.model();
  const model::ChairIds& ids = sim.chair().ids;
  const double dt = m->opt.timestep;
  const double d_m = sim.chair().platform.d_m;
  const long n_steps = std::lround(schedule.duration_s / dt);
  const long control_every = std::max(1L, std::lround(1.0 / (schedule.control_rate_hz * dt)));
  const long log_every = std::max(1L, std::lround(1.0 / (schedule.log_rate_hz * dt)));

  // the controller starts from the pose the chair was placed at
  control::Oracle truth = make_oracle(sim);
  driver.start(truth);
  control::Status status = control::Status::kOk;
  const char* abort_cause = nullptr;
  control::Reference ref = reference.at(0.0);

  for (long k = 0; k <= n_steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    const bool control_now = k % control_every == 0;
    const bool log_now = k % log_every == 0;

    // ground truth and reference once per instant that needs them
    contact::WheelContact wc;
    if (control_now || log_now) {
      wc = sim.contact().wheels(m, sim.data());
      truth = make_oracle(sim, wc);
      ref = reference.at(t);
    }

    // control at its rate, zero-order hold in between
    if (control_now) {
      status = driver.control(t, truth, ref, &abort_cause);
      ++result.control_steps;
      if (!control::is_usable(status)) {
        if (result.control_errors++ == 0) {
          result.first_error_status = static_cast<int>(status);
          result.first_error_t_s = t;
        }
      }
    }
    const Eigen::Vector2d tau = driver.begin_step();
    if (control_now && observers.period != nullptr)
      observers.period->on_period(t, truth, ref, status, tau);

    // log the state at t with the torque held from t on
    if (log_now) {
      const control::Reference& r = ref;
      Sample s;
      s.t_s = t;
      s.ref = r;
      s.ref_C = ahead(r.pose, d_m);
      s.pose_P = truth.pose_P;
      s.pose_C = ahead(truth.pose_P, d_m);
      s.eta = truth.eta;
      s.error = control::tracking_error(truth.pose_P, r.pose);
      s.pos_err_m = (s.pose_C.head<2>() - s.ref_C.head<2>()).norm();
      for (int i = 0; i < 2; ++i) {
        s.wheel_speed_radps[i] = sim.data()->qvel[ids.wheel_dof[i]];
        s.normal_load_N[i] = wc.normal_load_N[i];
        s.slip_mps[i] = wc.slip_mps[i];
        s.theta[i] = wc.theta[i];
        s.bristle_m[i] = wc.bristle_m[i];
      }
      s.torque_Nm = tau;
      s.loads = wheel_loads(m, sim.data(), ids);
      for (int j = 0; j < 3; ++j) s.accel_body_mps2[j] = sim.data()->sensordata[ids.imu_accel + j];
      s.ctrl_status = static_cast<int>(status);
      driver.estimate(&s.estimate);
      if (const control::TractionStage* ts = driver.traction()) {
        s.traction = true;
        s.reference_delay_s = ts->report().reference_delay_s;
        s.path_rate = ts->report().path_rate;
        s.law_torque_Nm = ts->report().law_Nm;
        s.stage_torque_Nm = ts->report().out_Nm;
        s.wheel_cap_Nm = ts->report().wheel_cap_Nm;
      }
      s.qpos = sim.data()->qpos;
      s.nq = m->nq;
      sink.record(s);
    }
    if (abort_cause != nullptr) {
      result.aborted = true;
      result.cause = abort_cause;
      result.t_end_s = t;
      return result;
    }
    // interrupted: what was computed up to this logged instant is kept
    if (log_now && schedule.stop != nullptr && schedule.stop->load(std::memory_order_relaxed)) {
      result.interrupted = true;
      result.cause = "interrupted by SIGINT or SIGTERM";
      result.t_end_s = t;
      return result;
    }
    if (k == n_steps) break;

    // sensors only on the steps whose readings the next control or log instant uses
    const bool read_next = (k + 1) % control_every == 0 || (k + 1) % log_every == 0;
    const StepCheck c = sim.step(tau.x(), tau.y(), read_next);
    result.t_end_s = t + dt;
    if (!c.ok) {
      result.diverged = true;
      result.cause = c.cause;
      result.t_end_s = t;
      return result;
    }
    driver.end_step(dt);
    if (observers.collisions != nullptr)
      observers.collisions->observe(m, sim.data(), t);  // contacts of the state at t
    // a physical end: the chair went over (rolled, or pitched past its anti-tip rollers)
    if (k % log_every == 0) {
      const model::ChassisState cs = model::chassis_state(m, sim.data(), ids);
      if (std::abs(cs.roll_rad) > kTipAngle_rad || std::abs(cs.pitch_rad) > kTipAngle_rad) {
        result.tipped = true;
        result.cause = std::abs(cs.roll_rad) > kTipAngle_rad
                           ? "chair tipped over (roll beyond 45 deg)"
                           : "chair tipped over (pitch beyond 45 deg)";
        result.t_end_s = t + dt;
        return result;
      }
    }
  }
  result.t_end_s = static_cast<double>(n_steps) * dt;
  return result;
}

}  // namespace wheeltwin::sim
