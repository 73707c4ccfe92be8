// The four forward ultrasound rangers as the chair reads them: each ranging cycle casts a
// cone of rays (the axis and two rings, at half the half-angle and at it) from the site and
// reads the nearest echo; the smooth floor, met at grazing incidence, returns none. Noise,
// dropouts (no echo: the maximum range), the reading's resolution and the 20 cm to max range
// clamp follow; the four sensors free-run, each with its own phase in the cycle.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "wheeltwin/model/chair_model.hpp"
#include "wheeltwin/scenario/sensor_spec.hpp"
#include "wheeltwin/sim/sensor_rng.hpp"

namespace wheeltwin::sim {

/// Most rays on each of the cone's two rings (ultrasound.cone_rays' limit).
inline constexpr int kMaxConeRays = 32;

/// Four rangers on the sites us_0 .. us_3. Never allocates after configure().
class UltrasoundModel {
 public:
  /// Set-up: resolves the sites; throws std::runtime_error when one is missing.
  void configure(const scenario::UltrasoundSpec& p, const mjModel* m, const model::ChairIds& ids,
                 double dt_s, const CounterRng& rng);
  /// Draws the sensors' phases; every reading starts at the maximum range (no echo yet).
  void reset() noexcept;
  /// True when some sensor starts a ranging cycle at the start of physics step `step`.
  bool ranges_at(long step) const noexcept;
  /// Ranges the sensors whose cycle starts at step, on d's kinematics of that instant.
  void sample(const mjModel* m, const mjData* d, long step) noexcept;
  /// The reading of sensor i [m].
  double range_m(int i) const noexcept { return range_m_[i]; }
  /// The nearest echo along the cone of sensor i on d's kinematics, before noise [m]
  /// (max_range_m when none).
  double nearest_echo_m(const mjModel* m, const mjData* d, int i) const noexcept;

 private:
  scenario::UltrasoundSpec p_{};
  CounterRng rng_;
  int floor_geom_ = -1;
  std::array<int, 4> site_{}, body_{};
  std::array<long, 4> phase_steps_{};
  std::array<std::uint64_t, 4> cycles_{};
  long period_steps_ = 1;
  int n_rays_ = 1;
  std::array<Eigen::Vector3d, 2 * kMaxConeRays + 1> dir_site_{};  // ray directions, site frame
  std::array<double, 4> range_m_{};
};

}  // namespace wheeltwin::sim
