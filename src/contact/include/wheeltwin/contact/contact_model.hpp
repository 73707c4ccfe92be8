// The contact-model hook: how the drive wheels get their tangential tyre forces. The twin's
// step loop calls apply() between mj_step1 and mj_step2 and after_step() after mj_step2; a
// model adds forces to mjData.qfrc_applied and keeps its state in mjData.userdata, so that
// copying a run's mjData copies the tyre state too.
#pragma once

#include <mujoco/mujoco.h>

#include "wheeltwin/model/chair_model.hpp"

namespace wheeltwin::contact {

/// What the contact model reports per drive wheel [right, left].
struct WheelContact {
  double normal_load_N[2] = {0.0, 0.0};  ///< Normal force on the wheel from the ground [N].
  double slip_mps[2] = {0.0, 0.0};       ///< Longitudinal slip speed r w - v_patch [m/s].
  double bristle_m[2] = {0.0, 0.0};      ///< LuGre bristle deflection (0 without LuGre) [m].
  double theta[2] = {1.0, 1.0};          ///< Road condition under the wheel [-].
  double friction_N[2] = {0.0, 0.0};     ///< Longitudinal friction force on the wheel [N].
};

/// A drive-wheel contact model. Parameters are constant after construction; all changing
/// state lives in mjData (userdata). No method allocates or throws.
class ContactModel {
 public:
  virtual ~ContactModel() = default;
  /// Name used in scenarios ("mujoco", ...).
  virtual const char* name() const noexcept = 0;
  /// mjData.userdata slots this model needs (reserved when the model is loaded).
  virtual int state_size() const noexcept { return 0; }
  /// Initialises the state in d (called after the initial pose is set).
  virtual void reset(const mjModel* m, mjData* d) const noexcept {
    (void)m;
    (void)d;
  }
  /// After mj_step1: adds tyre forces to d->qfrc_applied.
  virtual void apply(const mjModel* m, mjData* d) const noexcept {
    (void)m;
    (void)d;
  }
  /// After mj_step2: advances the state, caches loads for the next step.
  virtual void after_step(const mjModel* m, mjData* d) const noexcept {
    (void)m;
    (void)d;
  }
  /// Current per-wheel contact quantities.
  virtual WheelContact wheels(const mjModel* m, const mjData* d) const noexcept = 0;
};

/// Sum of the normal forces of the active contacts between geom and any other geom [N];
/// reads the last constraint solve, so call it after mj_step2 (or mj_forward).
double geom_normal_force(const mjModel* m, const mjData* d, int geom) noexcept;

}  // namespace wheeltwin::contact
