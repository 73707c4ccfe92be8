#include "wheeltwin/runtime/host_inputs.hpp"

namespace wheeltwin::runtime {

void HostInputs::on_command(double v_mps, double w_radps, double received_t_s) noexcept {
  command_.v_mps = v_mps;
  command_.w_radps = w_radps;
  command_.received_t_s = received_t_s;
  ++command_.id;
  trajectory_ = false;
}

void HostInputs::on_reference(const ReferencePayload& p, double t_s) noexcept {
  if (!buffer_.accept(p, t_s)) return;
  ++references_;
  trajectory_ = true;
}

}  // namespace wheeltwin::runtime
