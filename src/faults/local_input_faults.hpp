// Faults of the chair's local inputs and of its motors' cooling:
//   estop  pressed      the e-stop input reads pressed (SafetyInputs::estop) while open
//   motor  fan_blocked  the twin's motor thermal model heats gain_scale times faster per
//                       copper-loss watt (PeriodIo::thermal_gain_scale) while open
#pragma once

#include "wheeltwin/faults/fault.hpp"

namespace wheeltwin::faults {

/// The e-stop button pressed.
class EstopFault final : public Fault {
 public:
  explicit EstopFault(const scenario::FaultSpec& spec) noexcept : Fault(spec) {}
  void apply(deploy::PeriodIo& io) noexcept override;
};

/// A blocked motor fan: a factor on the temperature rise per copper-loss watt.
class FanBlockedFault final : public Fault {
 public:
  explicit FanBlockedFault(const scenario::FaultSpec& spec);
  void apply(deploy::PeriodIo& io) noexcept override;

 private:
  double gain_scale_ = 1.0;  // factor on the thermal gain [-]
};

}  // namespace wheeltwin::faults
