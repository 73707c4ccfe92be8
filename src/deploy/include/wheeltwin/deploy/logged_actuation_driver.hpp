// Open-loop replay of a flight log: each control period the logged actuation drives the
// plant, with no controller. A deployed log (SIL, HIL, the chair's runtime) holds the logged
// PWM and drive power through the runtime's DC motor model (ChairIo: back-EMF from the
// simulated wheel speed, current limit, parking brakes); a plain twin log, which has no PWM,
// holds the logged wheel torque.
#pragma once

#include <string>
#include <vector>

#include "wheeltwin/deploy/chair_io.hpp"
#include "wheeltwin/sim/twin_loop.hpp"

namespace wheeltwin::deploy {

/// The actuation of every logged control period, in order.
struct LoggedActuation {
  bool pwm = false;                  ///< True: PWM and drive power; false: wheel torque.
  std::vector<double> pwm_r, pwm_l;  ///< [%] (pwm).
  std::vector<bool> drive_enable;    ///< (pwm).
  std::vector<double> torque_r_Nm;   ///< At the wheels (torque).
  std::vector<double> torque_l_Nm;
  std::size_t periods() const noexcept { return pwm ? pwm_r.size() : torque_r_Nm.size(); }
};

/// A sim::TwinDriver that plays a LoggedActuation back, period k at the k-th control instant
/// (after the last period it holds the last one). Never allocates in the loop.
class LoggedActuationDriver final : public sim::TwinDriver {
 public:
  /// sim and actuation must outlive the driver; io's motor model is used in PWM mode.
  LoggedActuationDriver(const sim::Simulation& sim, const ChairIoParams& io,
                        const LoggedActuation& actuation) noexcept;
  void start(const control::Oracle& truth) noexcept override;
  control::Status control(double t_s, const control::Oracle& truth, const control::Reference& ref,
                          const char** abort_cause) noexcept override;
  Eigen::Vector2d begin_step() noexcept override;
  void end_step(double dt_s) noexcept override;
  /// The chair I/O (motor currents, applied actuation) in PWM mode.
  const ChairIo& io() const noexcept { return io_; }
  /// The torque held this period in torque mode [right, left] [N m].
  const Eigen::Vector2d& held_torque_Nm() const noexcept { return torque_; }

 private:
  ChairIo io_;
  const LoggedActuation& log_;
  std::size_t k_ = 0;
  Eigen::Vector2d torque_ = Eigen::Vector2d::Zero();
};

}  // namespace wheeltwin::deploy
