// One wheel driving a mass through a LuGre contact (dissertation eq. 3.14-3.19): the
// smallest model to check a tyre implementation against.
#pragma once

#include <Eigen/Core>

#include "wheeltwin/control/lugre.hpp"

namespace wheeltwin::control::models {

/// J w' = tau - r F,  M v' = F,  v_s = r w - v,  F = F_n (sigma0 z + sigma1 z' + sigma2 v_s).
/// State x = [w (wheel spin rate) [rad/s], v (carried speed) [m/s], z (bristle) [m]].
class SingleWheelModel {
 public:
  using State = Eigen::Vector3d;

  struct Params {
    double J_kgm2 = 0.1;         ///< Wheel spin inertia J [kg m^2].
    double M_kg = 80.0;          ///< Carried mass M [kg].
    double r_m = 0.17;           ///< Rolling radius r [m].
    double normal_load_N = 785;  ///< Normal load F_n [N].
    double theta = 1.0;          ///< Road condition [-].
    lugre::Params tyre{};        ///< LuGre parameters.
  };

  explicit SingleWheelModel(const Params& params) : p_(params) {}

  /// Slip speed r w - v [m/s].
  double slip_speed(const State& x) const noexcept { return p_.r_m * x[0] - x[1]; }
  /// Friction force on the mass F [N].
  double friction_force(const State& x) const noexcept;
  /// State derivative for wheel torque tau_Nm [N m].
  State xdot(const State& x, double tau_Nm) const noexcept;
  /// One classic RK4 step of dt_s [s] with the torque held.
  State rk4_step(const State& x, double tau_Nm, double dt_s) const noexcept;
  const Params& params() const noexcept { return p_; }

 private:
  Params p_;
};

}  // namespace wheeltwin::control::models
