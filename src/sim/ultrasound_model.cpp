#include "wheeltwin/sim/ultrasound_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace wheeltwin::sim {

void UltrasoundModel::configure(const scenario::UltrasoundSpec& p, const mjModel* m,
                                const model::ChairIds& ids, double dt_s, const CounterRng& rng) {
  p_ = p;
  rng_ = rng;
  floor_geom_ = ids.floor_geom;
  for (int i = 0; i < 4; ++i) {
    const std::string name = "us_" + std::to_string(i);
    site_[i] = mj_name2id(m, mjOBJ_SITE, name.c_str());
    if (site_[i] < 0) throw std::runtime_error("ultrasound: the model has no site '" + name + "'");
    body_[i] = m->site_bodyid[site_[i]];
  }
  period_steps_ = std::max(1L, std::lround(p.period_s / dt_s));
  // the axis, then two rings of rays: at half the half-angle and at the half-angle
  dir_site_[0] = Eigen::Vector3d::UnitZ();
  const int ring = p.cone_half_angle_rad > 0.0 ? static_cast<int>(p.cone_rays) : 0;
  n_rays_ = 1;
  for (const double polar : {0.5 * p.cone_half_angle_rad, p.cone_half_angle_rad}) {
    for (int k = 0; k < ring; ++k) {
      const double az = 2.0 * std::numbers::pi * k / ring;
      const double s = std::sin(polar);
      dir_site_[n_rays_++] = {s * std::cos(az), s * std::sin(az), std::cos(polar)};
    }
  }
}

void UltrasoundModel::reset() noexcept {
  for (int i = 0; i < 4; ++i) {
    phase_steps_[i] = static_cast<long>(rng_.uniform01(kStreamRangePhase + i, 0) *
                                        static_cast<double>(period_steps_));
    cycles_[i] = 0;
    range_m_[i] = p_.max_range_m;
  }
}

bool UltrasoundModel::ranges_at(long step) const noexcept {
  for (int i = 0; i < 4; ++i) {
    if (step % period_steps_ == phase_steps_[i]) return true;
  }
  return false;
}

double UltrasoundModel::nearest_echo_m(const mjModel* m, const mjData* d, int i) const noexcept {
  const int site = site_[i];
  const mjtNum* pos = d->site_xpos + 3 * site;
  const mjtNum* R = d->site_xmat + 9 * site;
  double nearest = p_.max_range_m;
  for (int k = 0; k < n_rays_; ++k) {
    const Eigen::Vector3d& u = dir_site_[k];
    mjtNum vec[3];
    for (int r = 0; r < 3; ++r)
      vec[r] = R[3 * r] * u[0] + R[3 * r + 1] * u[1] + R[3 * r + 2] * u[2];
    int geom = -1;
    const mjtNum dist = mj_ray(m, d, pos, vec, nullptr, 1, body_[i], &geom);
    if (dist < 0.0 || geom == floor_geom_) continue;
    nearest = std::min(nearest, static_cast<double>(dist));
  }
  return nearest;
}

void UltrasoundModel::sample(const mjModel* m, const mjData* d, long step) noexcept {
  for (int i = 0; i < 4; ++i) {
    if (step % period_steps_ != phase_steps_[i]) continue;
    const std::uint64_t c = cycles_[i]++;
    double r = nearest_echo_m(m, d, i);
    const bool dropout = rng_.uniform01(kStreamRangeDropout + i, c) < p_.dropout_probability;
    if (dropout || r >= p_.max_range_m) {
      // no echo: the output sits at its limit
      range_m_[i] = p_.max_range_m;
      continue;
    }
    r = std::clamp(r + p_.noise_m * rng_.normal(kStreamRangeNoise + i, c), p_.min_range_m,
                   p_.max_range_m);
    range_m_[i] = std::clamp(quantise(r, p_.resolution_m), p_.min_range_m, p_.max_range_m);
  }
}

}  // namespace wheeltwin::sim
