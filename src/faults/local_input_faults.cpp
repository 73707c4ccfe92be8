#include "local_input_faults.hpp"

namespace wheeltwin::faults {

void EstopFault::apply(deploy::PeriodIo& io) noexcept {
  if (io.sample && active(io.t_s)) io.sample->safety.estop = true;
}

FanBlockedFault::FanBlockedFault(const scenario::FaultSpec& spec)
    : Fault(spec), gain_scale_(spec.param("gain_scale", 1.0)) {}

void FanBlockedFault::apply(deploy::PeriodIo& io) noexcept {
  if (io.thermal_gain_scale && active(io.t_s)) *io.thermal_gain_scale *= gain_scale_;
}

}  // namespace wheeltwin::faults
