#include <array>

#include "wheeltwin/control/backstepping.hpp"
#include "wheeltwin/control/backstepping_robust.hpp"
#include "wheeltwin/control/backstepping_slip.hpp"
#include "wheeltwin/control/kanayama.hpp"
#include "wheeltwin/control/sliding_mode.hpp"
#include "wheeltwin/control/switching_endgame.hpp"
#include "wheeltwin/control/tracking_law.hpp"
#include "wheeltwin/control/velocity_loops.hpp"

namespace wheeltwin::control {
namespace {

// one row per law: its scenario name and how to make it
struct LawEntry {
  const char* name;
  std::unique_ptr<TrackingLaw> (*make)();
};

template <typename Law>
std::unique_ptr<TrackingLaw> make_one() {
  return std::make_unique<Law>();
}

constexpr std::array kLaws{
    LawEntry{KanayamaLaw::kName, &make_one<KanayamaLaw>},
    LawEntry{BacksteppingLaw::kName, &make_one<BacksteppingLaw>},
    LawEntry{BacksteppingRobustLaw::kName, &make_one<BacksteppingRobustLaw>},
    LawEntry{BacksteppingSlipLaw::kName, &make_one<BacksteppingSlipLaw>},
    LawEntry{SlidingModeLaw::kName, &make_one<SlidingModeLaw>},
    LawEntry{SlidingModeRobustLaw::kName, &make_one<SlidingModeRobustLaw>},
    LawEntry{SwitchingEndgameLaw::kName, &make_one<SwitchingEndgameLaw>},
    LawEntry{VelocityLoopsLaw::kName, &make_one<VelocityLoopsLaw>},
};

constexpr auto kNames = [] {
  std::array<const char*, kLaws.size()> names{};
  for (std::size_t i = 0; i < kLaws.size(); ++i) names[i] = kLaws[i].name;
  return names;
}();

}  // namespace

std::unique_ptr<TrackingLaw> make_law(std::string_view name) {
  for (const LawEntry& e : kLaws) {
    if (name == e.name) return e.make();
  }
  return nullptr;
}

std::span<const char* const> law_names() noexcept {
  return kNames;
}

}  // namespace wheeltwin::control
