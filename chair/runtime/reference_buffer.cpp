#include "wheeltwin/runtime/reference_buffer.hpp"

#include <cmath>

#include "wheeltwin/control/tracking_error.hpp"

namespace wheeltwin::runtime {
namespace {

bool finite(const ReferenceSample& s) noexcept {
  for (double v : {s.t_s, s.x_m, s.y_m, s.th_rad, s.v_mps, s.w_radps, s.a_mps2, s.w_dot_radps2}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

control::Reference to_reference(const ReferenceSample& s) noexcept {
  control::Reference r;
  r.pose = {s.x_m, s.y_m, s.th_rad};
  r.eta = {s.v_mps, s.w_radps};
  r.eta_dot = {s.a_mps2, s.w_dot_radps2};
  return r;
}

}  // namespace

void ReferenceBuffer::clear() noexcept {
  head_ = 0;
  size_ = 0;
  id_ = 0;
  ended_ = false;
}

bool ReferenceBuffer::accept(const ReferencePayload& p, double arrival_t_s) noexcept {
  bool ok = p.trajectory_id != 0 && p.count >= 1 && p.count <= ReferencePayload::kMaxSamples &&
            std::isfinite(p.host_t_s) && std::isfinite(arrival_t_s);
  for (double v : p.anchor) ok = ok && std::isfinite(v);
  for (std::size_t i = 0; ok && i < p.count; ++i) ok = finite(p.samples[i]);
  if (!ok) {
    ++rejected_;
    return false;
  }

  // a new trajectory starts from an empty buffer; the clock offset keeps the fastest transit
  const double offset = arrival_t_s - p.host_t_s;
  if (p.trajectory_id != id_) {
    clear();
    id_ = p.trajectory_id;
    anchor_ = p.anchor;
    offset_s_ = offset;
  } else if (offset < offset_s_) {
    offset_s_ = offset;
  }
  last_arrival_s_ = arrival_t_s;

  // samples in time order, each once; a full ring drops its oldest
  for (std::size_t i = 0; i < p.count; ++i) {
    const ReferenceSample& s = p.samples[i];
    if (size_ > 0 && !(s.t_s > sample(size_ - 1).t_s)) continue;
    if (size_ == kCapacity) {
      head_ = (head_ + 1) % kCapacity;
      --size_;
    }
    ring_[(head_ + size_) % kCapacity] = s;
    ++size_;
    ended_ = false;
  }
  if ((p.flags & ReferencePayload::kFlagFinal) != 0 && size_ > 0 &&
      sample(size_ - 1).t_s <= p.samples[p.count - 1].t_s) {
    ended_ = true;
  }
  return true;
}

double ReferenceBuffer::lead_s(double t_s) const noexcept {
  return size_ == 0 ? 0.0 : sample(size_ - 1).t_s - (t_s - offset_s_);
}

ReferenceLookup ReferenceBuffer::at(double t_s, control::Reference* out) const noexcept {
  if (size_ == 0) return ReferenceLookup::kDry;
  const double tau = t_s - offset_s_;
  const ReferenceSample& last = sample(size_ - 1);
  if (tau > last.t_s) {
    if (!ended_) return ReferenceLookup::kDry;
    *out = control::Reference{};
    out->pose = {last.x_m, last.y_m, last.th_rad};
    return ReferenceLookup::kHold;
  }
  if (tau <= sample(0).t_s) {
    *out = to_reference(sample(0));
    return ReferenceLookup::kOk;
  }

  // the first sample after tau, by bisection over the ordered ring
  std::size_t lo = 0, hi = size_ - 1;  // sample(lo).t < tau <= sample(hi).t
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (sample(mid).t_s < tau ? lo : hi) = mid;
  }
  const control::Reference a = to_reference(sample(lo)), b = to_reference(sample(hi));
  const double u = (tau - sample(lo).t_s) / (sample(hi).t_s - sample(lo).t_s);
  *out = a;
  out->pose.head<2>() += u * (b.pose.head<2>() - a.pose.head<2>());
  out->pose.z() += u * control::wrap_angle(b.pose.z() - a.pose.z());
  out->eta += u * (b.eta - a.eta);
  out->eta_dot += u * (b.eta_dot - a.eta_dot);
  return ReferenceLookup::kOk;
}

}  // namespace wheeltwin::runtime
