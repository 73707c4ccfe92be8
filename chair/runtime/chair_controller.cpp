#include "wheeltwin/runtime/chair_controller.hpp"

#include <cmath>

#include "wheeltwin/control/tracking_error.hpp"

namespace wheeltwin::runtime {
namespace {

// supervisor faults under which the chair is not following a received trajectory
constexpr std::uint32_t kStopFaults = kFaultWatchdog | kFaultCommandRange | kFaultObstacle |
                                      kFaultOverrun | kFaultReferenceDry | kFaultJoystickNotNeutral;
// ids of the runtime's own per-period commands in trajectory mode, above any link count
constexpr std::uint64_t kTrajectoryCommandIds = 1ull << 48;

}  // namespace

control::Status ChairController::configure(const RuntimeConfig& config) {
  const control::Status s = loop_.configure(config.loop, config.law, config.gains);
  if (s != control::Status::kOk) return s;
  supervisor_ = SafetySupervisor(config.safety);
  monitor_ = SensorMonitor(config.sensors);
  motor_ = config.motor;
  period_s_ = 1.0 / config.loop.rate_hz;
  have_last_ = false;
  need_reset_ = true;
  ref_ = control::Reference{};
  anchored_id_ = 0;
  following_ = false;
  trajectory_command_ = MotionCommand{};
  trajectory_command_.id = kTrajectoryCommandIds;
  return loop_.reset(Eigen::Vector3d::Zero(), 0.0);
}

void ChairController::anchor(const Eigen::Vector3d& ref_pose) noexcept {
  const Eigen::Vector3d& here = loop_.state().pose_P;
  anchor_rot_rad_ = control::wrap_angle(here.z() - ref_pose.z());
  anchor_ref_ = ref_pose;
  anchor_odo_ = here;
}

Eigen::Vector3d ChairController::to_odometry(const Eigen::Vector3d& p) const noexcept {
  const double c = std::cos(anchor_rot_rad_), s = std::sin(anchor_rot_rad_);
  const Eigen::Vector2d d = p.head<2>() - anchor_ref_.head<2>();
  return {anchor_odo_.x() + c * d.x() - s * d.y(), anchor_odo_.y() + s * d.x() + c * d.y(),
          p.z() + anchor_rot_rad_};
}

void ChairController::integrate_setpoint(const Eigen::Vector2d& sp, double h) noexcept {
  // the limited setpoint, integrated for P_r; at rest it holds the chair where it is
  ref_.eta_dot = h > 0.0 ? Eigen::Vector2d((sp - ref_.eta) / h) : Eigen::Vector2d::Zero();
  ref_.eta = sp;
  ref_.eta_ddot.setZero();
  if (sp.isZero(0.0)) {
    ref_.pose = loop_.state().pose_P;
  } else {
    ref_.pose.x() += h * sp.x() * std::cos(ref_.pose.z());
    ref_.pose.y() += h * sp.x() * std::sin(ref_.pose.z());
    ref_.pose.z() += h * sp.y();
  }
}

StepReport ChairController::step(const SensorSample& sample, bool sample_ok,
                                 const MotionCommand* command, double t_s,
                                 const ReferenceBuffer* reference) noexcept {
  StepReport rep;
  const double dt = have_last_ ? t_s - last_t_s_ : period_s_;
  last_t_s_ = t_s;
  have_last_ = true;

  // trajectory mode: this period's sample of the host's reference is the command the
  // supervisor judges (speed and yaw-rate range, acceleration limits), received when the
  // host's last frame arrived, so a silent host trips the watchdog as in velocity mode
  // (unless the trajectory has ended); none when the samples ran dry
  control::Reference wanted;
  ReferenceLookup lookup = ReferenceLookup::kDry;
  if (reference != nullptr) {
    lookup = reference->at(t_s, &wanted);
    command = nullptr;
    if (lookup != ReferenceLookup::kDry) {
      trajectory_command_.received_t_s = reference->ended() ? t_s : reference->last_arrival_s();
      trajectory_command_.v_mps = wanted.eta.x();
      trajectory_command_.w_radps = wanted.eta.y();
      ++trajectory_command_.id;
      command = &trajectory_command_;
    }
  }

  // plausibility of the finite readings, then the supervisor: it may cut everything below
  if (sample_ok) {
    rep.sensor_checks = monitor_.check(sample.meas);
  } else {
    monitor_.restart();
  }
  SafetyInputs in = sample.safety;
  in.t_s = t_s;
  in.sensor_faults = rep.sensor_checks;
  rep.safety = supervisor_.step(in, command, dt);
  if (reference != nullptr && lookup == ReferenceLookup::kDry &&
      rep.safety.mode == Mode::kAutomatic) {
    rep.safety.faults |= kFaultReferenceDry;
  }
  rep.sample_ok = sample_ok;
  rep.actuation.drive_enable = rep.safety.drive_enable;
  if (!sample_ok || rep.safety.force_stop || !rep.safety.drive_enable) {
    need_reset_ = true;
    following_ = following_ && sample_ok;  // a lost sample alone keeps the anchor
    return rep;
  }

  // after any stop the law restarts from the current estimate, reference on the chair
  if (need_reset_) {
    // (a restart, not a reset: the AHRS yaw stays relative to the heading at boot)
    loop_.restart(sample.meas.t_s - period_s_);
    ref_ = control::Reference{};
    ref_.pose = loop_.state().pose_P;
    need_reset_ = false;
  }

  // the reference: the host's trajectory while the supervisor passes it (rate limits only),
  // else the limited setpoint integrated (velocity mode, and every stop)
  const Eigen::Vector2d& sp = rep.safety.setpoint;
  const double h = std::fmin(std::fmax(dt, 0.0), period_s_ * 10.0);
  const bool follow = reference != nullptr && lookup != ReferenceLookup::kDry &&
                      rep.safety.mode == Mode::kAutomatic && (rep.safety.faults & kStopFaults) == 0;
  if (follow) {
    // a new trajectory starts at its anchor; after a stop it resumes from where the chair is
    if (reference->trajectory_id() != anchored_id_) {
      const auto& a = reference->anchor();
      anchor({a[0], a[1], a[2]});
      anchored_id_ = reference->trajectory_id();
    } else if (!following_) {
      anchor(wanted.pose);
    }
    const bool clipped = (rep.safety.faults & (kFaultAccelClipped | kFaultYawAccelClipped)) != 0;
    const Eigen::Vector2d eta_dot =
        clipped ? (h > 0.0 ? Eigen::Vector2d((sp - ref_.eta) / h) : Eigen::Vector2d::Zero())
                : wanted.eta_dot;
    ref_.pose = to_odometry(wanted.pose);
    ref_.eta = sp;
    ref_.eta_dot = eta_dot;
    ref_.eta_ddot.setZero();
  } else {
    integrate_setpoint(sp, h);
  }
  following_ = follow;

  // library step, then torque to PWM through the motor model
  rep.command = loop_.step(sample.meas, nullptr, ref_);
  if (!control::is_usable(rep.command.status)) {
    need_reset_ = true;
    return rep;
  }
  for (int i = 0; i < 2; ++i) {
    rep.actuation.pwm[i] =
        pwm_for_torque(motor_, rep.command.torque_Nm[i], sample.meas.wheel_speed_radps[i]);
  }
  return rep;
}

}  // namespace wheeltwin::runtime
