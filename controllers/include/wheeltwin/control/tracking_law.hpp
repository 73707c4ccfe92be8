// The interface every tracking law of the library implements. A law maps the plant state
// and the reference to wheel torques; the ControlLoop around it does input checks,
// estimation, limits and status.
#pragma once

#include <limits>
#include <memory>
#include <span>
#include <string_view>

#include "wheeltwin/control/gains.hpp"
#include "wheeltwin/control/lugre.hpp"
#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control {

/// A tracking law. configure() runs at set-up and may allocate; reset() and compute() never
/// allocate and never throw.
class TrackingLaw {
 public:
  virtual ~TrackingLaw() = default;

  /// Name used in scenarios, e.g. "kanayama".
  virtual const char* name() const noexcept = 0;
  /// The gains this law reads, with defaults and ranges.
  virtual std::span<const GainSpec> gain_specs() const noexcept = 0;
  /// True when the law needs bristle states, loads and road condition (slip laws).
  virtual bool needs_friction_state() const noexcept { return false; }
  /// The tyre model a slip law was configured with (its friction-state estimate uses the
  /// same), or nullptr for laws without one.
  virtual const lugre::Params* tyre_model() const noexcept { return nullptr; }

  /// Stores the platform parameters and gains (missing gains take their defaults).
  /// Returns kInvalidParameter when a value is outside its GainSpec range.
  virtual Status configure(const PlatformParams& platform, const GainSet& gains) = 0;
  /// Clears the law's internal state (integrators, filters).
  virtual void reset() noexcept = 0;
  /// Computes the unsaturated wheel torques [right, left] [N m] for one control period
  /// dt_s [s]. Returns kOk, or an error status (the loop then commands zero torque).
  virtual Status compute(const PlantState& state, const Reference& ref, double dt_s,
                         Eigen::Vector2d* torque_Nm) noexcept = 0;
  /// Called after compute() with the torque actually applied after limits, so that
  /// integrators can stop winding up. Default: nothing.
  virtual void on_applied(const Eigen::Vector2d& applied_Nm) noexcept { (void)applied_Nm; }
  /// Switches the law's saturation compensation (the slip laws' command-filtered
  /// backstepping compensation, docs/traction.md) on or off; the ControlLoop turns it on with
  /// its traction stage. Default: nothing (the law has none).
  virtual void set_saturation_compensation(bool on) noexcept { (void)on; }
  /// The law's Lyapunov function at the last compute(), or NaN if it has none.
  virtual double lyapunov() const noexcept { return std::numeric_limits<double>::quiet_NaN(); }
};

/// Creates the law called name; nullptr for an unknown name. Allocates (set-up only).
std::unique_ptr<TrackingLaw> make_law(std::string_view name);

/// Names of every law make_law() knows, in a stable order.
std::span<const char* const> law_names() noexcept;

}  // namespace wheeltwin::control
