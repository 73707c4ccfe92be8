// One logged instant of a twin run, handed to a SampleSink at the log rate.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include "wheeltwin/control/types.hpp"
#include "wheeltwin/sim/wheel_loads.hpp"

namespace wheeltwin::sim {

/// The state estimator's view of one instant (the EKF's, when the controller runs one).
struct EstimateSample {
  bool present = false;                                     ///< False: no estimator ran.
  Eigen::Vector3d pose_P = Eigen::Vector3d::Zero();         ///< Estimated pose of P.
  Eigen::Vector2d eta = Eigen::Vector2d::Zero();            ///< Estimated v [m/s], w [rad/s].
  Eigen::Vector2d normal_load_N = Eigen::Vector2d::Zero();  ///< Estimated [right, left] [N].
  Eigen::Vector2d slip_mps = Eigen::Vector2d::Zero();       ///< Estimated slip speeds [m/s].
  double theta = 1.0;                                       ///< Estimated road condition [-].
  double theta_sigma = 0.0;                                 ///< Its standard deviation [-].
};

/// Everything the run outputs need at one log instant. Poses are x [m], y [m], th [rad].
struct Sample {
  double t_s = 0.0;
  control::Reference ref;                            ///< Reference of the axle point P_r.
  Eigen::Vector3d ref_C = Eigen::Vector3d::Zero();   ///< Reference centre of mass C_r.
  Eigen::Vector3d pose_C = Eigen::Vector3d::Zero();  ///< Actual centre of mass C.
  Eigen::Vector3d pose_P = Eigen::Vector3d::Zero();  ///< Actual axle midpoint P.
  Eigen::Vector2d eta = Eigen::Vector2d::Zero();     ///< Actual v [m/s], w [rad/s].
  Eigen::Vector3d error = Eigen::Vector3d::Zero();   ///< Controller error e_x, e_y, e_th of P.
  double pos_err_m = 0.0;                            ///< |C - C_r| [m].
  Eigen::Vector2d wheel_speed_radps = Eigen::Vector2d::Zero();
  Eigen::Vector2d torque_Nm = Eigen::Vector2d::Zero();  ///< Torque held on the motors.
  Eigen::Vector2d normal_load_N = Eigen::Vector2d::Zero();
  Eigen::Vector2d slip_mps = Eigen::Vector2d::Zero();
  Eigen::Vector2d theta = Eigen::Vector2d::Ones();
  Eigen::Vector2d bristle_m = Eigen::Vector2d::Zero();
  Eigen::Vector3d accel_body_mps2 = Eigen::Vector3d::Zero();  ///< IMU specific force.
  /// Contact-solve normal loads and wheel positions (sim/wheel_loads.hpp).
  WheelLoads loads;
  int ctrl_status = 0;             ///< Last control::Status as int.
  bool traction = false;           ///< The controller's traction stage ran (the fields below).
  double reference_delay_s = 0.0;  ///< Governor: reference delay behind the clock [s].
  double path_rate = 1.0;          ///< Governor: path rate ds/dt of the reference [-].
  Eigen::Vector2d law_torque_Nm = Eigen::Vector2d::Zero();    ///< The law's torque [N m].
  Eigen::Vector2d stage_torque_Nm = Eigen::Vector2d::Zero();  ///< After the stage [N m].
  Eigen::Vector2d wheel_cap_Nm = Eigen::Vector2d::Zero();     ///< The stage's caps [N m].
  EstimateSample estimate;                                    ///< The estimator's view.
  const mjtNum* qpos = nullptr;  ///< Full state for replay (nq values).
  int nq = 0;
};

/// Receives samples during a run. record() must not allocate (preallocate at set-up).
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual void record(const Sample& sample) noexcept = 0;
};

}  // namespace wheeltwin::sim
