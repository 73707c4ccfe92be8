// Whether a run's reference lies inside the chair's friction and stability limits, computed
// from the reference alone and the road, slope and plant: a quasi-static load-transfer model
// of the chair (mass at its centre of gravity, drive wheels carrying all traction and side
// force, swivel casters none) gives each wheel's normal load and each drive wheel's friction
// demand at every logged reference instant.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "wheeltwin/contact/road_map.hpp"
#include "wheeltwin/model/chair_model.hpp"
#include "wheeltwin/run/timeseries_columns.hpp"
#include "wheeltwin/scenario/road_spec.hpp"

namespace wheeltwin::run {

/// The chair's mass geometry for the load-transfer model, in the chassis frame (x ahead of
/// the axle midpoint P, heights above the ground).
struct ChairStatics {
  double m_kg = 0.0;            ///< Total mass (chair, wheels, occupant) [kg].
  double com_x_m = 0.0;         ///< Centre of gravity ahead of P [m].
  double com_h_m = 0.0;         ///< Centre of gravity above the ground [m].
  double track_half_m = 0.0;    ///< Half the drive-wheel track R [m].
  double caster_x_m = 0.0;      ///< Caster contacts ahead of P [m] (> com_x_m).
  double caster_half_m = 0.0;   ///< Half the caster track [m].
  double yaw_inertia_kgm2 = 0;  ///< Yaw inertia about the centre of gravity [kg m^2].
};

/// Measures the statics of plant standing settled on level ground (settle_standing). Set-up
/// only; throws std::runtime_error when the model has no casters.
ChairStatics measure_statics(const model::ChairModel& plant);

/// The friction demand above which a reference counts as infeasible: the share of the
/// tyre's peak friction a drive wheel may use, keeping a reserve for the feedback [-].
inline constexpr double kFeasibleFrictionUse = 0.9;
/// The share of a wheel's static load on the level it must keep [-].
inline constexpr double kFeasibleLoadFraction = 0.1;

/// The verdict on one reference.
struct ReferenceLimits {
  double friction_use_max = 0.0;       ///< Largest drive-wheel |F| / (mu_peak F_n) [-].
  double load_fraction_min = 0.0;      ///< Smallest wheel load / its static load on the level [-].
  bool feasible = true;                ///< Both within kFeasibleFrictionUse, kFeasibleLoadFraction.
  double first_infeasible_t_s = -1.0;  ///< First instant outside (-1: none) [s].
};

/// Quasi-static loads of the four ground wheels (drive right, drive left, caster right,
/// caster left) [N] and the drive wheels' longitudinal and lateral forces [N] for the
/// chair's P moving at v_mps, w_radps with rates a_mps2, w_dot_radps2, heading_rad on road.
struct WheelDemand {
  double load_N[4] = {0, 0, 0, 0};
  double fx_N[2] = {0, 0};
  double fy_N[2] = {0, 0};
};
WheelDemand wheel_demand(const ChairStatics& c, const scenario::RoadSpec& road, double v_mps,
                         double w_radps, double a_mps2, double w_dot_radps2, double heading_rad);

/// The classification of a reference fed one logged row at a time (the same sums as
/// classify_reference). Construct at set-up; add() allocates nothing.
class ReferenceClassifier {
 public:
  ReferenceClassifier(const ChairStatics& c, const scenario::RoadSpec& road);
  /// Adds the next logged row (rows in time order).
  void add(const Row& row) noexcept;
  /// The verdict on the rows added so far.
  ReferenceLimits result() const noexcept;

 private:
  ChairStatics c_;
  scenario::RoadSpec road_;
  contact::RoadMap map_;
  bool tyre_;
  WheelDemand level_;
  ReferenceLimits out_;
  Row prev_{};
  std::size_t rows_ = 0;
};

/// Classifies the reference logged in rows (its pose, speeds and their finite differences,
/// the first one taken from the chair's initial speeds, so a reference that starts at speed
/// while the chair stands asks for that step) on road: the peak friction at each reference wheel
/// position is the tyre's mu_s / theta there (LuGre and relaxation tyres) or road.friction (MuJoCo
/// contact).
ReferenceLimits classify_reference(const std::vector<Row>& rows, const ChairStatics& c,
                                   const scenario::RoadSpec& road);

}  // namespace wheeltwin::run
