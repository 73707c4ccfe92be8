#include <array>

#include "wheeltwin/control/kanayama.hpp"
#include "wheeltwin/control/tracking_law.hpp"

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
