#include "wheeltwin/faults/fault_injector.hpp"

#include <stdexcept>

#include "command_faults.hpp"
#include "local_input_faults.hpp"
#include "wheeltwin/faults/sensor_faults.hpp"

namespace wheeltwin::faults {
namespace {

// the faults of a scenario, applied in list order each period
class FaultInjector final : public deploy::FaultHook {
 public:
  explicit FaultInjector(std::vector<std::unique_ptr<Fault>> faults) : faults_(std::move(faults)) {}
  void apply(deploy::PeriodIo& io) noexcept override {
    // the thermal factor is the product of this period's open fan faults
    if (io.thermal_gain_scale) *io.thermal_gain_scale = 1.0;
    for (const auto& f : faults_) f->apply(io);
  }

 private:
  std::vector<std::unique_ptr<Fault>> faults_;
};

std::unique_ptr<Fault> make_fault(const scenario::FaultSpec& spec, std::uint64_t seed) {
  const std::string& t = spec.target;
  if (t == "encoder" || t == "ahrs" || t == "range" || t == "temperature")
    return std::make_unique<SensorFault>(spec, seed);
  if (t == "command") return std::make_unique<CommandFault>(spec, seed);
  if (t == "estop") return std::make_unique<EstopFault>(spec);
  if (t == "motor") return std::make_unique<FanBlockedFault>(spec);
  throw std::invalid_argument("fault: unknown target '" + t + "'");
}

}  // namespace

std::unique_ptr<deploy::FaultHook> make_fault_hook(const std::vector<scenario::FaultSpec>& faults,
                                                   std::uint64_t seed) {
  if (faults.empty()) return nullptr;
  std::vector<std::unique_ptr<Fault>> made;
  made.reserve(faults.size());
  for (std::size_t i = 0; i < faults.size(); ++i)
    made.push_back(make_fault(faults[i], fault_stream_seed(seed, i)));
  return std::make_unique<FaultInjector>(std::move(made));
}

}  // namespace wheeltwin::faults
