// The wheel-lift scale of the dynamic stability tests (after ISO 7176-2, docs/stability.md):
// a run's contact-solve loads scored as no wheel lift, transient wheel lift, anti-tip rollers
// take load, or tips over.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace wheeltwin::run {

/// The classes, from best to worst.
enum class LiftClass { kNoLift = 0, kTransientLift = 1, kAntiTipLoad = 2, kTipped = 3 };

/// "no wheel lift", "transient wheel lift", "anti-tip rollers take load", "tips over".
const char* to_string(LiftClass c) noexcept;
/// The standard's score of a class: 3 (no wheel lift) down to 0 (tips over).
int lift_score(LiftClass c) noexcept;

/// Ground wheels in the order of the loads: drive right, drive left, caster right, left.
inline constexpr const char* kGroundWheelNames[4] = {"drive right", "drive left", "caster right",
                                                     "caster left"};

/// One run's loads over time, sampled at increasing t_s.
struct LoadTrace {
  std::vector<double> t_s;
  std::vector<std::array<double, 4>> wheel_N;     ///< Ground wheels' normal loads [N].
  std::vector<std::array<double, 2>> anti_tip_N;  ///< Anti-tip rollers' normal loads [N].
  /// Per sample and wheel: the wheel crosses a step edge (a surface transition, whose loss of
  /// contact the standard does not count as wheel lift). Empty: none.
  std::vector<std::array<bool, 4>> transition;
  bool tipped = false;  ///< The run ended with the chair over (status tipped).
};

/// The thresholds of the scale.
struct LiftRules {
  double contact_load_N = 1.0;    ///< A wheel below this has no normal force [N].
  double min_lift_s = 0.020;      ///< Loss of contact longer than this is wheel lift [s].
  double anti_tip_load_N = 1.0;   ///< A roller above this takes load [N].
  double min_anti_tip_s = 0.020;  ///< ... for longer than this [s].
};

/// The score of one trace.
struct LiftScore {
  LiftClass cls = LiftClass::kNoLift;
  std::array<double, 4> longest_lift_s{};  ///< Longest counted loss of contact per wheel [s].
  int lifted_wheel = -1;                   ///< Wheel with the longest counted lift (-1: none).
  double first_lift_t_s = -1.0;            ///< Start of the first counted lift (-1: none) [s].
  double anti_tip_time_s = 0.0;            ///< Longest time a roller carried load [s].
  double peak_anti_tip_N = 0.0;            ///< Largest roller load [N].
  double min_load_N = 0.0;                 ///< Lowest ground-wheel load outside transitions [N].
  double min_load_t_s = 0.0;               ///< When [s].
  int min_load_wheel = -1;                 ///< Which wheel.
  std::string detail;                      ///< One line: what decided the class.
};

/// Scores trace: tipped wins; then a roller loaded beyond anti_tip_load_N for longer than
/// min_anti_tip_s; then a ground wheel below contact_load_N for longer than min_lift_s
/// outside transitions; else no wheel lift. An interval lasts from its first sample to the
/// first sample back in contact (a run ending lifted: one more sample interval).
/// Throws std::invalid_argument for a trace whose vectors differ in length or whose times do
/// not increase.
LiftScore score_wheel_lift(const LoadTrace& trace, const LiftRules& rules = {});

}  // namespace wheeltwin::run
