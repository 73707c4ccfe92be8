// The machinery every tyre model of the drive wheels shares: the contact frame at each
// wheel's patch (longitudinal, lateral, spin about the normal), the slip velocities, the
// normal loads cached from MuJoCo's last solve, and the implicit treatment of the tyre's
// damping through the contact-space inverse inertia. A tyre law supplies the patch physics.
#pragma once

#include "wheeltwin/contact/contact_model.hpp"
#include "wheeltwin/contact/road_map.hpp"

namespace wheeltwin::contact {

/// The wheels a tyre model acts on (1 or 2; index 0 is the right drive wheel of the chair).
struct TyreWheels {
  int count = 2;
  int body[2] = {-1, -1};  ///< Wheel bodies.
  int geom[2] = {-1, -1};  ///< Collision geoms touching the ground (spheres).
  int dof[2] = {-1, -1};   ///< Wheel spin dofs (their joint axis is the axle).

  /// The chair's two drive wheels.
  static TyreWheels of_chair(const model::ChairIds& ids) noexcept;
};

/// What a tyre law returns for one wheel and one step. Components: longitudinal, lateral,
/// spin (the spin component is a force at the bore radius: moment = bore radius x force).
struct PatchLawStep {
  double force_N[3] = {0, 0, 0};         ///< Force on the wheel at the end of the step [N].
  double slope_Ns_per_m[3] = {0, 0, 0};  ///< d force / d slip over the step (>= 0) [N s/m].
};

/// Base of the tyre contact models. Per wheel it keeps kSlotsPerWheel values in
/// mjData.userdata: the law's state, the cached normal load, the applied force, the slip (now
/// and at the start of the previous step), the road condition, a contact flag, the wheel's turn
/// over the step and its contact rows at the step's end. The patch is the point of the ground's
/// surface under the wheel (MuJoCo's contact point lies half the penetration deeper). apply()
/// solves
///   (I + dt C A) F = F0 + C (v_e - v_end*) - dt C a_smooth
/// for the tangential forces F of all wheels, where F0 and C (diagonal) come from the law at
/// the step's predicted midpoint slip s* (extrapolated from the last two steps, then once
/// more at the midpoint the first solve predicts when that moved it by more than 0.1 mm/s),
/// v_end* = 2 s* - v the predicted end slip, v_e the start velocity read in the frame the wheel
/// will have turned to by the step's end, A = J M^-1 J^T the contact-space inverse inertia and
/// a_smooth the contact-space acceleration of every other force of the step (gravity, bias,
/// passive, actuators, and the constraint forces of the last solve). The force acts along the
/// frame of mid-step. after_step() advances the law's state with the midpoint of the slips
/// MuJoCo actually reached (exact for a slip frozen over the step), each read in its own
/// frame, and caches the normal loads. Nothing allocates.
class PatchContact : public ContactModel {
 public:
  static constexpr int kLawSlots = 3;
  /// Dofs moving a wheel whose contact rows are kept between apply() and after_step().
  static constexpr int kMaxChainDofs = 8;
  static constexpr int kSlotsPerWheel = 17 + 3 * kMaxChainDofs;

  PatchContact(const TyreWheels& wheels, const RoadMap& road, double bore_radius_m);

  int state_size() const noexcept override { return kSlotsPerWheel * wheels_.count; }
  void reset(const mjModel* m, mjData* d) const noexcept override;
  void apply(const mjModel* m, mjData* d) const noexcept override;
  void after_step(const mjModel* m, mjData* d) const noexcept override;
  WheelContact wheels(const mjModel* m, const mjData* d) const noexcept override;

  /// Tangential force on wheel i applied in the last step [longitudinal, lateral, spin] [N]
  /// (spin: moment / bore radius).
  const double* applied_force_N(const mjData* d, int i) const noexcept;
  /// The law's state of wheel i (kLawSlots values).
  const double* law_state(const mjData* d, int i) const noexcept;
  const RoadMap& road() const noexcept { return road_; }
  double bore_radius_m() const noexcept { return bore_radius_m_; }

 protected:
  /// Advances the law of one wheel by dt_s from state (kLawSlots) at slip velocity slip_mps
  /// (3: longitudinal, lateral, bore radius x spin, positive where the ground pushes the
  /// wheel that way) with normal load normal_load_N, road condition theta and wheel-centre
  /// ground speed ground_speed_mps; writes the new state and the end-of-step force and slope.
  /// Whether law_step() uses ground_speed_mps (it costs a Jacobian per wheel and call).
  virtual bool needs_ground_speed() const noexcept { return false; }
  virtual void law_step(const double* state, const double slip_mps[3], double theta,
                        double normal_load_N, double ground_speed_mps, double dt_s,
                        double* state_out, PatchLawStep& out) const noexcept = 0;

 private:
  // contact frame rows (3 x nv), slip and rate of turn about the normal of wheel i; false
  // when it has no ground contact
  bool patch_rows(const mjModel* m, mjData* d, int i, mjtNum* rows, double slip_mps[3],
                  double* ground_speed_mps, double* turn_rate_radps, double p_W[3]) const noexcept;
  void cache_loads(const mjModel* m, mjData* d) const noexcept;

  TyreWheels wheels_;
  RoadMap road_;
  double bore_radius_m_;
};

}  // namespace wheeltwin::contact
