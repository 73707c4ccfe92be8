#include "wheeltwin/run/reference_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "wheeltwin/contact/road_map.hpp"
#include "wheeltwin/input/setup_error.hpp"

namespace wheeltwin::run {

namespace {

constexpr double kG_mps2 = 9.81;

// position of body b in the chassis frame of d
Eigen::Vector3d in_chassis(const mjData* d, int chassis, const mjtNum* world) {
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * chassis);
  const Eigen::Vector3d p(d->xpos[3 * chassis], d->xpos[3 * chassis + 1], d->xpos[3 * chassis + 2]);
  return R.transpose() * (Eigen::Vector3d(world[0], world[1], world[2]) - p);
}

}  // namespace

ChairStatics measure_statics(const model::ChairModel& plant) {
  const mjModel* m = plant.model.get();
  const model::ChairIds& ids = plant.ids;
  if (ids.caster_geom[0] < 0 || ids.caster_geom[1] < 0)
    throw input::SetupError(plant.path.string(), "no caster_right/left_collision geoms");
  // settle on level ground: a copy of the model with vertical gravity
  std::unique_ptr<mjModel, model::ModelDeleter> level(mj_copyModel(nullptr, m));
  level->opt.gravity[0] = level->opt.gravity[1] = 0.0;
  level->opt.gravity[2] = -kG_mps2;
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(level.get()), mj_deleteData);
  model::settle_standing(level.get(), d.get());
  const int chassis = ids.chassis_body;
  ChairStatics c;
  c.m_kg = m->body_subtreemass[chassis];
  const Eigen::Vector3d com = in_chassis(d.get(), chassis, d->subtree_com + 3 * chassis);
  const double r_m = m->geom_size[3 * ids.wheel_geom[0]];
  c.com_x_m = com.x();
  c.com_h_m = com.z() + r_m;
  const int wr = m->geom_bodyid[ids.wheel_geom[0]];
  c.track_half_m = std::abs(in_chassis(d.get(), chassis, d->xpos + 3 * wr).y());
  const int cr = m->geom_bodyid[ids.caster_geom[0]];
  const Eigen::Vector3d caster = in_chassis(d.get(), chassis, d->xpos + 3 * cr);
  c.caster_x_m = caster.x();
  c.caster_half_m = std::abs(caster.y());
  // yaw inertia of every body of the chair about the vertical through the centre of gravity
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] != m->body_rootid[chassis]) continue;
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> Rb(d->ximat + 9 * b);
    const Eigen::Vector3d I(m->body_inertia[3 * b], m->body_inertia[3 * b + 1],
                            m->body_inertia[3 * b + 2]);
    const double izz = (Rb * I.asDiagonal() * Rb.transpose())(2, 2);
    const double dx = d->xipos[3 * b] - d->subtree_com[3 * chassis];
    const double dy = d->xipos[3 * b + 1] - d->subtree_com[3 * chassis + 1];
    c.yaw_inertia_kgm2 += izz + m->body_mass[b] * (dx * dx + dy * dy);
  }
  return c;
}

WheelDemand wheel_demand(const ChairStatics& c, const scenario::RoadSpec& road, double v_mps,
                         double w_radps, double a_mps2, double w_dot_radps2, double heading_rad) {
  // gravity in the chair's frame on the tilted ground
  const double rel = heading_rad - road.slope_heading_rad;
  const double g_along = -kG_mps2 * std::sin(road.slope_rad) * std::cos(rel);
  const double g_lat = kG_mps2 * std::sin(road.slope_rad) * std::sin(rel);
  const double g_n = kG_mps2 * std::cos(road.slope_rad);
  // acceleration of the centre of gravity, com_x_m ahead of P
  const double ax = a_mps2 - c.com_x_m * w_radps * w_radps;
  const double ay = v_mps * w_radps + c.com_x_m * w_dot_radps2;
  // ground forces on the chair: longitudinal and lateral on the drive wheels only
  const double fx = c.m_kg * (ax - g_along);
  const double fy = c.m_kg * (ay - g_lat);
  // pitch: the casters carry what the moment about the drive-wheel contacts leaves them
  const double n_total = c.m_kg * g_n;
  const double n_front = (n_total * c.com_x_m - fx * c.com_h_m) / c.caster_x_m;
  const double n_rear = n_total - n_front;
  // roll: each axle takes the roll moment in proportion to its load
  const double roll = fy * c.com_h_m;
  const double k_rear = n_total != 0 ? n_rear / n_total * roll / (2.0 * c.track_half_m) : 0;
  const double k_front = n_total != 0 ? n_front / n_total * roll / (2.0 * c.caster_half_m) : 0;
  WheelDemand out;
  // a left turn (fy > 0) loads the right (outer) wheels
  out.load_N[0] = 0.5 * n_rear + k_rear;
  out.load_N[1] = 0.5 * n_rear - k_rear;
  out.load_N[2] = 0.5 * n_front + k_front;
  out.load_N[3] = 0.5 * n_front - k_front;
  // yaw about the centre of gravity: differential traction against the side force at P
  const double dfx = (c.yaw_inertia_kgm2 * w_dot_radps2 + c.com_x_m * fy) / c.track_half_m;
  out.fx_N[0] = 0.5 * fx + 0.5 * dfx;
  out.fx_N[1] = 0.5 * fx - 0.5 * dfx;
  const double n_drive = out.load_N[0] + out.load_N[1];
  for (int i = 0; i < 2; ++i) out.fy_N[i] = n_drive > 0 ? fy * out.load_N[i] / n_drive : 0.5 * fy;
  return out;
}

ReferenceClassifier::ReferenceClassifier(const ChairStatics& c, const scenario::RoadSpec& road)
    : c_(c),
      road_(road),
      map_(road_),
      tyre_(road.contact != scenario::ContactKind::kMujoco),
      level_(wheel_demand(c, scenario::RoadSpec{}, 0, 0, 0, 0, 0)) {
  out_.load_fraction_min = std::numeric_limits<double>::infinity();
}

void ReferenceClassifier::add(const Row& n) noexcept {
  const std::size_t i = rows_++;
  const Row r = prev_;
  prev_ = n;
  prev_.qpos = nullptr;
  if (i == 0) return;
  // the interval from the previous row r to n
  const double dt = n.t_s - r.t_s;
  if (dt <= 0) return;
  double a = (n.ref.eta.x() - r.ref.eta.x()) / dt;
  double w_dot = (n.ref.eta.y() - r.ref.eta.y()) / dt;
  // the first interval: the reference's step from the chair's initial speeds (a reference
  // that starts moving while the chair stands asks for that step within one log interval)
  if (i == 1) {
    a += (r.ref.eta.x() - r.eta.x()) / dt;
    w_dot += (r.ref.eta.y() - r.eta.y()) / dt;
  }
  const double th = r.ref.pose.z();
  const WheelDemand wd = wheel_demand(c_, road_, r.ref.eta.x(), r.ref.eta.y(), a, w_dot, th);
  bool inside = true;
  for (int w = 0; w < 4; ++w) {
    const double f = wd.load_N[w] / level_.load_N[w];
    out_.load_fraction_min = std::min(out_.load_fraction_min, f);
    inside = inside && f >= kFeasibleLoadFraction;
  }
  for (int w = 0; w < 2; ++w) {
    // the reference's wheel contact: R to the right (w = 0) or left of P_r
    const double side = w == 0 ? -c_.track_half_m : c_.track_half_m;
    const double x = r.ref.pose.x() - side * std::sin(th);
    const double y = r.ref.pose.y() + side * std::cos(th);
    const double mu =
        tyre_ ? road_.tyre.lugre.longitudinal.mu_s / map_.theta_at(x, y) : road_.friction;
    const double load = std::max(wd.load_N[w], 0.0);
    const double demand = std::hypot(wd.fx_N[w], wd.fy_N[w]);
    const double use = load > 0 ? demand / (mu * load) : (demand > 0 ? INFINITY : 0.0);
    out_.friction_use_max = std::max(out_.friction_use_max, use);
    inside = inside && use <= kFeasibleFrictionUse;
  }
  if (!inside && out_.feasible) {
    out_.feasible = false;
    out_.first_infeasible_t_s = r.t_s;
  }
}

ReferenceLimits ReferenceClassifier::result() const noexcept {
  ReferenceLimits out = out_;
  if (!std::isfinite(out.load_fraction_min)) out.load_fraction_min = 1.0;
  return out;
}

ReferenceLimits classify_reference(const std::vector<Row>& rows, const ChairStatics& c,
                                   const scenario::RoadSpec& road) {
  ReferenceClassifier classifier(c, road);
  for (const Row& r : rows) classifier.add(r);
  return classifier.result();
}

}  // namespace wheeltwin::run
