// One run's physics: an mjData on a shared chair model, the drive-wheel contact model, and
// the step that divides mj_step into step1 -> actuation -> contact forces -> step2 with
// divergence detection.
#pragma once

#include <mujoco/mujoco.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "wheeltwin/contact/contact_model.hpp"
#include "wheeltwin/model/chair_model.hpp"
#include "wheeltwin/sim/sensor_chain.hpp"

namespace wheeltwin::sim {

/// Why a step could not be taken.
struct StepCheck {
  bool ok = true;
  const char* cause = nullptr;  ///< Static text: "mjWARN_BADQACC", "non-finite qpos", ...
};

/// Per-run settings (the timestep and integrator belong to the model: see model::PlantChanges).
struct PhysicsSettings {
  double settle_s = 0.3;  ///< Zero-torque settling before t = 0 so contacts are loaded [s].
};

/// A state of motion to start from (multiple shooting from a logged state).
struct StartMotion {
  double v_mps = 0.0;              ///< Speed of P along the heading [m/s].
  double w_radps = 0.0;            ///< Yaw rate [rad/s].
  double wheel_radps[2] = {0, 0};  ///< Drive-wheel speeds [right, left] [rad/s].
  /// Warm-up before t = 0, one entry per period of warmup_period_s (empty: none): the logged
  /// motion before the start (P's speed [m/s] and yaw rate [rad/s] at the start of each
  /// period, linear in between and reaching v_mps, w_radps at t = 0) is held on the chassis
  /// after every step while the wheels take the period's torques [N m], so that what the
  /// start motion does not give (tyre bristles, wheel slip, lateral drift, casters, pitch)
  /// has taken up the motion's history at t = 0; the chair is then put back at the start pose
  /// and keeps its warmed-up wheel speeds.
  std::vector<double> warmup_v_mps, warmup_w_radps, warmup_torque_r_Nm, warmup_torque_l_Nm;
  double warmup_period_s = 0.005;
  /// Where the warm-up starts: the pose of P [x m, y m, heading rad] warmup_v_mps.size()
  /// periods before the start.
  double warmup_pose[3] = {0, 0, 0};
};

/// An mjData and a contact model on a shared model::ChairModel.
class Simulation {
 public:
  /// Makes the run's data. The chair (and its mjModel) must outlive the Simulation.
  Simulation(const model::ChairModel& chair, std::unique_ptr<contact::ContactModel> contact,
             const PhysicsSettings& settings);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Places P at start_pose (x, y, heading), at rest, settles it with zero torque, and sets
  /// the time to 0. Returns a failed check when settling already diverges.
  StepCheck reset(double x_m, double y_m, double heading_rad) noexcept;
  /// Sets the settled chair in motion (call right after reset()): P at motion.v_mps along the
  /// heading, turning at motion.w_radps, the drive wheels at motion.wheel_radps, the swivel
  /// casters trailing and rolling as in a steady motion at that speed and yaw rate. Without a
  /// warm-up the contacts' internal states start at rest and take up the motion in the first
  /// steps; with one (motion.warmup_s) they have taken it up at t = 0. Returns a failed check
  /// when the warm-up diverges.
  StepCheck set_motion(const StartMotion& motion) noexcept;
  /// One physics step holding torque [right, left] [N m] on the motors. Never allocates.
  /// With sensors false, MuJoCo's sensor stage is skipped for this step (sensordata keeps
  /// its previous values); the state evolves identically.
  /// The chair's sensor models, when sensors ask for them, run MuJoCo's sensor stage on the
  /// steps they sample.
  StepCheck step(double tau_r_Nm, double tau_l_Nm, bool sensors = true) noexcept;

  /// Set-up: the sensor chain the controller reads (default: ideal) and the run's seed.
  /// Takes effect from the next reset(). Throws std::runtime_error on a model without the
  /// rangers' sites.
  void configure_sensors(const scenario::SensorSpec& spec, std::uint64_t seed);
  /// What the chair's sensors give at t_s [s] (call at the current time).
  control::Measurements measurements(double t_s) const noexcept {
    return sensors_.read(m_, d_, chair_.ids, t_s, start_heading_rad_);
  }
  const SensorChain& sensors() const noexcept { return sensors_; }

  const mjModel* model() const noexcept { return m_; }
  mjData* data() noexcept { return d_; }
  const mjData* data() const noexcept { return d_; }
  const model::ChairModel& chair() const noexcept { return chair_; }
  const contact::ContactModel& contact() const noexcept { return *contact_; }
  /// Simulated time since reset [s] (kept by the twin: MuJoCo's own clock includes settling).
  double time_s() const noexcept { return t_s_; }
  /// Heading at reset [rad]: the AHRS reports yaw relative to it.
  double start_heading_rad() const noexcept { return start_heading_rad_; }

  /// How far above its place an appearing obstacle waits, out of reach of every contact
  /// and rangefinder (their echoes end at 6 m) [m].
  static constexpr double kHiddenLift_m = 50.0;

 private:
  // set_motion's casters: trailing and rolling at speed v_mps and yaw rate w_radps of P
  void align_casters(double v_mps, double w_radps) noexcept;
  // the chair moved rigidly so that P is at (x_m, y_m) heading heading_to_rad, its velocities
  // turned with it
  void place(double x_m, double y_m, double heading_to_rad) noexcept;
  // the heading of the chassis (its forward axis in the world)
  double heading_rad() const noexcept;
  // an appearing obstacle: a mocap body named obstacle_<k> whose body user value is appear_s
  struct Appearing {
    int body = 0, mocap = 0;
    double appear_s = 0.0;
  };
  void place_appearing() noexcept;

  const model::ChairModel& chair_;
  const mjModel* m_;
  const mjModel* m_without_sensors_;
  mjData* d_;
  std::unique_ptr<contact::ContactModel> contact_;
  PhysicsSettings settings_;
  double t_s_ = 0.0;
  double start_heading_rad_ = 0.0;
  long step_count_ = 0;
  int warnings_seen_[mjNWARNING] = {};
  std::vector<Appearing> appearing_;
  bool settling_ = false;  // reset() is settling: appearing obstacles stay hidden
  SensorChain sensors_;
};

}  // namespace wheeltwin::sim
