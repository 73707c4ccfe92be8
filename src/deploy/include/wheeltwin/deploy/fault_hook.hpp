// The seam between the twin's deployed loop (SIL or HIL) and fault injection: once per
// control period the loop hands the hook what the chair's sensors measured and what the
// host sent, and the hook may change or drop either before the chair runtime sees them.
#pragma once

#include "wheeltwin/runtime/hardware.hpp"
#include "wheeltwin/runtime/safety_supervisor.hpp"

namespace wheeltwin::deploy {

/// The inputs of one control period of the chair runtime, as a fault may alter them.
struct PeriodIo {
  double t_s = 0.0;                           ///< Twin time of this period [s].
  runtime::SensorSample* sample = nullptr;    ///< Sensors as measured; may be changed.
  bool* sample_ok = nullptr;                  ///< False: no fresh sample reaches the runtime.
  runtime::MotionCommand* command = nullptr;  ///< The host's command of this period.
  bool* command_sent = nullptr;               ///< False: the command never arrives.
  double* thermal_gain_scale = nullptr;       ///< Factor on the motors' temperature rise per
                                              ///< copper-loss watt (a blocked fan raises it);
                                              ///< the twin's motor thermal model applies it.
};

/// Fault injection applied by the deployed loop. apply() runs in the control period: it
/// never allocates and never throws.
class FaultHook {
 public:
  virtual ~FaultHook() = default;
  virtual void apply(PeriodIo& io) noexcept = 0;
};

}  // namespace wheeltwin::deploy
