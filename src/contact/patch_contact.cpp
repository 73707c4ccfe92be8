#include "wheeltwin/contact/patch_contact.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace wheeltwin::contact {
namespace {

// userdata slots of one wheel (after the law's kLawSlots)
constexpr int kLoad = 3, kForce = 4, kSlip = 7, kTheta = 10, kActive = 11, kPrevSlip = 12,
              kTurn = 15, kChainLength = 16, kEndRows = 17;
constexpr int kMaxRows = 6;

using RowMatrix = Eigen::Matrix<double, kMaxRows, kMaxRows>;
using RowVector = Eigen::Matrix<double, kMaxRows, 1>;

void cross(const double a[3], const double b[3], double out[3]) noexcept {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

bool normalize(double v[3]) noexcept {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n < 1e-9) return false;
  for (int k = 0; k < 3; ++k) v[k] /= n;
  return true;
}

// a wheel's contact rows (3 x nv) once its heading has turned by an angle (its cosine c and
// sine s) about the normal: the columns of dofs fixed to the moving bodies turn with the frame
// (unchanged), the world translations of free joints do not, so their (longitudinal, lateral)
// entries rotate
void turn_rows(const mjModel* m, const mjtNum* rows, double c, double s, mjtNum* out) noexcept {
  const int nv = m->nv;
  mju_copy(out, rows, 3 * nv);
  for (int k = 0; k < nv; ++k) {
    const int j = m->dof_jntid[k];
    if (m->jnt_type[j] != mjJNT_FREE || k - m->jnt_dofadr[j] >= 3) continue;
    out[k] = c * rows[k] + s * rows[nv + k];
    out[nv + k] = -s * rows[k] + c * rows[nv + k];
  }
}

// the dofs that move a body, deepest first (its own, then its ancestors'): the only nonzero
// columns of a Jacobian of a point on it; returns their count, or -1 beyond max
int dof_chain(const mjModel* m, int body, int* dofs, int max) noexcept {
  while (body > 0 && m->body_dofnum[body] == 0) body = m->body_parentid[body];
  int n = 0;
  for (int k = body > 0 ? m->body_dofadr[body] + m->body_dofnum[body] - 1 : -1; k >= 0;
       k = m->dof_parentid[k]) {
    if (n == max) return -1;
    dofs[n++] = k;
  }
  return n;
}

double dot_nv(const mjtNum* a, const mjtNum* b, int n) noexcept {
  double s = 0.0;
  for (int k = 0; k < n; ++k) s += a[k] * b[k];
  return s;
}

}  // namespace

TyreWheels TyreWheels::of_chair(const model::ChairIds& ids) noexcept {
  TyreWheels w;
  w.count = 2;
  for (int i = 0; i < 2; ++i) {
    w.body[i] = ids.wheel_body[i];
    w.geom[i] = ids.wheel_geom[i];
    w.dof[i] = ids.wheel_dof[i];
  }
  return w;
}

PatchContact::PatchContact(const TyreWheels& wheels, const RoadMap& road, double bore_radius_m)
    : wheels_(wheels), road_(road), bore_radius_m_(bore_radius_m) {}

const double* PatchContact::applied_force_N(const mjData* d, int i) const noexcept {
  return d->userdata + kSlotsPerWheel * i + kForce;
}

const double* PatchContact::law_state(const mjData* d, int i) const noexcept {
  return d->userdata + kSlotsPerWheel * i;
}

bool PatchContact::patch_rows(const mjModel* m, mjData* d, int i, mjtNum* rows, double slip_mps[3],
                              double* ground_speed_mps, double* turn_rate_radps,
                              double p_W[3]) const noexcept {
  const int nv = m->nv;
  const int g = wheels_.geom[i];
  // the deepest contact of the wheel's geom with anything
  int c = -1;
  for (int k = 0; k < d->ncon; ++k) {
    const mjContact& con = d->contact[k];
    if (con.geom1 != g && con.geom2 != g) continue;
    if (c < 0 || con.dist < d->contact[c].dist) c = k;
  }
  if (c < 0) return false;
  const mjContact& con = d->contact[c];

  // contact frame: normal up from the ground, forward = axle x normal, lateral = normal x forward
  double n[3] = {con.frame[0], con.frame[1], con.frame[2]};
  if (con.geom1 == g) {
    for (double& v : n) v = -v;
  }
  const int jnt = m->dof_jntid[wheels_.dof[i]];
  const double axle[3] = {d->xaxis[3 * jnt], d->xaxis[3 * jnt + 1], d->xaxis[3 * jnt + 2]};
  double fwd[3], lat[3];
  cross(axle, n, fwd);
  if (!normalize(fwd)) return false;
  cross(n, fwd, lat);
  // the patch on the ground's surface: MuJoCo's contact point lies mid-way through the
  // penetration, half of it below the ground (the wheel would roll on a radius that much
  // larger than its centre's height, which is the rolling radius of the platform model)
  for (int k = 0; k < 3; ++k) p_W[k] = con.pos[k] - 0.5 * con.dist * n[k];

  // rows of the contact-space Jacobian: forward and lateral point velocity, r_b x spin
  const int mark = d->pstack;
  mjtNum* jacp = mj_stackAlloc(d, 3 * nv);
  mjtNum* jacr = mj_stackAlloc(d, 3 * nv);
  mj_jac(m, d, jacp, jacr, p_W, wheels_.body[i]);
  for (int k = 0; k < nv; ++k) {
    rows[k] = fwd[0] * jacp[k] + fwd[1] * jacp[nv + k] + fwd[2] * jacp[2 * nv + k];
    rows[nv + k] = lat[0] * jacp[k] + lat[1] * jacp[nv + k] + lat[2] * jacp[2 * nv + k];
    rows[2 * nv + k] =
        bore_radius_m_ * (n[0] * jacr[k] + n[1] * jacr[nv + k] + n[2] * jacr[2 * nv + k]);
  }
  // slip: the ground (static) pushes against the patch's velocity
  for (int r = 0; r < 3; ++r) slip_mps[r] = -dot_nv(rows + r * nv, d->qvel, nv);
  // the wheel's rate of turn about the normal (its heading's)
  double w_n = 0.0;
  for (int k = 0; k < nv; ++k)
    w_n += (n[0] * jacr[k] + n[1] * jacr[nv + k] + n[2] * jacr[2 * nv + k]) * d->qvel[k];
  *turn_rate_radps = w_n;

  // ground speed of the wheel centre along the forward direction, for laws that use it
  double v_c = 0.0;
  if (needs_ground_speed()) {
    mj_jac(m, d, jacp, nullptr, d->xpos + 3 * wheels_.body[i], wheels_.body[i]);
    for (int k = 0; k < nv; ++k)
      v_c += (fwd[0] * jacp[k] + fwd[1] * jacp[nv + k] + fwd[2] * jacp[2 * nv + k]) * d->qvel[k];
  }
  *ground_speed_mps = v_c;
  d->pstack = mark;
  return true;
}

void PatchContact::cache_loads(const mjModel* m, mjData* d) const noexcept {
  for (int i = 0; i < wheels_.count; ++i) {
    d->userdata[kSlotsPerWheel * i + kLoad] = geom_normal_force(m, d, wheels_.geom[i]);
  }
}

void PatchContact::reset(const mjModel* m, mjData* d) const noexcept {
  for (int k = 0; k < state_size(); ++k) d->userdata[k] = 0.0;
  for (int i = 0; i < wheels_.count; ++i) d->userdata[kSlotsPerWheel * i + kTheta] = 1.0;
  cache_loads(m, d);
}

void PatchContact::apply(const mjModel* m, mjData* d) const noexcept {
  const int nv = m->nv;
  const int rows = 3 * wheels_.count;
  const double dt = m->opt.timestep;
  const int mark = d->pstack;
  mjtNum* J = mj_stackAlloc(d, rows * nv);
  mjtNum* J_mid = mj_stackAlloc(d, rows * nv);
  mjtNum* J_end = mj_stackAlloc(d, rows * nv);
  mjtNum* X = mj_stackAlloc(d, rows * nv);
  mjtNum* qfrc = mj_stackAlloc(d, nv);

  // per-wheel frames and slips; the midpoint slip first extrapolated from the last step
  // (none after landing: the start slip)
  RowVector v = RowVector::Zero(), mid = RowVector::Zero();
  double theta[2] = {1.0, 1.0}, v_ground[2] = {0.0, 0.0};
  bool active[2] = {false, false};
  for (int i = 0; i < wheels_.count; ++i) {
    double* u = d->userdata + kSlotsPerWheel * i;
    double slip[3], p_W[3], turn_rate = 0.0;
    mjtNum* Ji = J + 3 * i * nv;
    const bool was_active = u[kActive] != 0.0;
    active[i] = patch_rows(m, d, i, Ji, slip, &v_ground[i], &turn_rate, p_W);
    u[kActive] = active[i] ? 1.0 : 0.0;
    u[kTurn] = 0.0;
    if (!active[i]) {
      mju_zero(Ji, 3 * nv);
      mju_zero(J_mid + 3 * i * nv, 3 * nv);
      mju_zero(J_end + 3 * i * nv, 3 * nv);
      for (int k = 0; k < kLawSlots; ++k) u[k] = 0.0;  // bristles unload in the air
      continue;
    }
    theta[i] = road_.theta_at(p_W[0], p_W[1]);
    u[kTheta] = theta[i];
    for (int r = 0; r < 3; ++r) {
      v[3 * i + r] = slip[r];
      mid[3 * i + r] = was_active ? 1.5 * slip[r] - 0.5 * u[kPrevSlip + r] : slip[r];
      u[kSlip + r] = slip[r];
    }
    // the wheel's heading turns over the step: the force acts in the frame of mid-step and
    // the end slip is read in the frame of the step's end (in the start frame a turning
    // chair's velocity, which must rotate with it, would read as a lateral slip of v w dt
    // and the solve would let the chair drift outwards at that speed)
    u[kTurn] = turn_rate * dt;
    const double c = std::cos(0.5 * u[kTurn]), sn = std::sin(0.5 * u[kTurn]);
    turn_rows(m, Ji, c, sn, J_mid + 3 * i * nv);
    turn_rows(m, Ji, c * c - sn * sn, 2.0 * sn * c, J_end + 3 * i * nv);
    // the end-frame rows on the wheel's dof chain, for after_step (the kinematics stay)
    int chain[kMaxChainDofs];
    const int len = dof_chain(m, wheels_.body[i], chain, kMaxChainDofs);
    u[kChainLength] = len;
    for (int r = 0; r < 3 && len > 0; ++r) {
      for (int c2 = 0; c2 < len; ++c2)
        u[kEndRows + r * kMaxChainDofs + c2] = J_end[(3 * i + r) * nv + chain[c2]];
    }
  }

  // contact-space inverse inertia A = J_mid M^-1 J_mid^T and smooth acceleration
  // a = J_mid M^-1 f_smooth from half solves (M = L' D L): with X = D^-1/2 L'^-1 J_mid^T and
  // x_f = D^-1/2 L'^-1 f_smooth, A = X^T X and a = X^T x_f. f_smooth holds every force of the
  // step but the tyre's, the constraint forces as the last solve left them (the normal loads,
  // which couple into the patch through roll and pitch). The start velocity is read in the end
  // frame, the accelerations in the frame of mid-step (their turn over half a step is second
  // order)
  mj_solveM2(m, d, X, J_mid, rows);
  mj_fwdActuation(m, d);
  for (int k = 0; k < nv; ++k) {
    qfrc[k] = d->qfrc_passive[k] - d->qfrc_bias[k] + d->qfrc_actuator[k] + d->qfrc_applied[k] +
              d->qfrc_constraint[k];
  }
  mj_solveM2(m, d, qfrc, qfrc, 1);
  RowMatrix A = RowMatrix::Zero();
  RowVector a = RowVector::Zero(), v_start = RowVector::Zero();
  for (int r = 0; r < rows; ++r) {
    a[r] = dot_nv(X + r * nv, qfrc, nv);
    for (int q = 0; q <= r; ++q) A(r, q) = A(q, r) = dot_nv(X + r * nv, X + q * nv, nv);
    v_start[r] = -dot_nv(J_end + r * nv, d->qvel, nv);
  }

  // the law's force F0 and slope C at the midpoint slip s*, then implicit damping about the
  // predicted end slip v_end* = 2 s* - v: F = F0 + C (v_end - v_end*), v_end = v - dt (a + A F);
  // a second pass linearises the law again at the midpoint that solve predicts (a Newton
  // step: the slip of a wheel breaking away changes a lot within one step)
  RowVector F = RowVector::Zero();
  for (int pass = 0; pass < 2; ++pass) {
    if (pass > 0) {
      RowVector again = 0.5 * (v + v_start - dt * (a + A * F));
      if ((again - mid).cwiseAbs().maxCoeff() < 1e-4) break;
      mid = again;
    }
    RowVector F0 = RowVector::Zero(), C = RowVector::Zero();
    for (int i = 0; i < wheels_.count; ++i) {
      if (!active[i]) continue;
      const double* u = d->userdata + kSlotsPerWheel * i;
      double next[kLawSlots];
      PatchLawStep s;
      law_step(u, mid.data() + 3 * i, theta[i], u[kLoad], v_ground[i], dt, next, s);
      for (int r = 0; r < 3; ++r) {
        F0[3 * i + r] = s.force_N[r];
        C[3 * i + r] = std::max(s.slope_Ns_per_m[r], 0.0);  // a falling curve stays explicit
      }
    }
    const RowVector v_end_pred = 2.0 * mid - v;
    const RowMatrix lhs = RowMatrix::Identity() + dt * C.asDiagonal() * A;
    const RowVector rhs = F0 + C.cwiseProduct(v_start - v_end_pred) - dt * C.cwiseProduct(a);
    F = lhs.partialPivLu().solve(rhs);
  }

  // generalised forces J_mid^T F
  for (int i = 0; i < wheels_.count; ++i) {
    double* u = d->userdata + kSlotsPerWheel * i;
    for (int r = 0; r < 3; ++r) {
      const double f = active[i] ? F[3 * i + r] : 0.0;
      u[kForce + r] = f;
      const mjtNum* Jr = J_mid + (3 * i + r) * nv;
      for (int k = 0; k < nv; ++k) d->qfrc_applied[k] += Jr[k] * f;
    }
  }
  d->pstack = mark;
}

void PatchContact::after_step(const mjModel* m, mjData* d) const noexcept {
  // bristle state: advanced once, with the slip the step actually reached
  const int mark = d->pstack;
  mjtNum* Ji = mj_stackAlloc(d, 3 * m->nv);
  mjtNum* J_end = mj_stackAlloc(d, 3 * m->nv);
  for (int i = 0; i < wheels_.count; ++i) {
    double* u = d->userdata + kSlotsPerWheel * i;
    if (u[kActive] == 0.0) continue;
    // the end slip in the end frame, from the rows apply() kept (the kinematics are still the
    // step's start) or, for a law that needs the ground speed or a deep dof chain, anew
    double slip[3], v_ground = 0.0;
    int chain[kMaxChainDofs];
    const int len = static_cast<int>(u[kChainLength]);
    if (len > 0 && !needs_ground_speed() &&
        dof_chain(m, wheels_.body[i], chain, kMaxChainDofs) == len) {
      for (int r = 0; r < 3; ++r) {
        double v = 0.0;
        for (int c = 0; c < len; ++c) v += u[kEndRows + r * kMaxChainDofs + c] * d->qvel[chain[c]];
        slip[r] = -v;
      }
    } else {
      double turn_rate = 0.0, p_W[3];
      if (!patch_rows(m, d, i, Ji, slip, &v_ground, &turn_rate, p_W)) continue;
      turn_rows(m, Ji, std::cos(u[kTurn]), std::sin(u[kTurn]), J_end);
      for (int r = 0; r < 3; ++r) slip[r] = -dot_nv(J_end + r * m->nv, d->qvel, m->nv);
    }
    // slip over the step: the midpoint of the start and end slips (second order in dt)
    double mid[3];
    for (int r = 0; r < 3; ++r) mid[r] = 0.5 * (u[kSlip + r] + slip[r]);
    double next[kLawSlots];
    PatchLawStep s;
    law_step(u, mid, u[kTheta], u[kLoad], v_ground, m->opt.timestep, next, s);
    for (int k = 0; k < kLawSlots; ++k) u[k] = next[k];
    for (int r = 0; r < 3; ++r) {
      u[kPrevSlip + r] = u[kSlip + r];
      u[kSlip + r] = slip[r];
    }
  }
  d->pstack = mark;
  // normal loads for the next step
  cache_loads(m, d);
}

WheelContact PatchContact::wheels(const mjModel* m, const mjData* d) const noexcept {
  (void)m;
  WheelContact out;
  for (int i = 0; i < wheels_.count; ++i) {
    const double* u = d->userdata + kSlotsPerWheel * i;
    out.normal_load_N[i] = u[kLoad];
    out.slip_mps[i] = u[kSlip];
    out.bristle_m[i] = u[0];
    out.theta[i] = u[kTheta];
    out.friction_N[i] = u[kForce];
  }
  return out;
}

}  // namespace wheeltwin::contact
