#include "wheeltwin/faults/sensor_faults.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "wheeltwin/common/sampler.hpp"
#include "wheeltwin/scenario/fault_loader.hpp"

namespace wheeltwin::faults {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kTargets[] = {"encoder", "ahrs", "range", "temperature"};

SensorFault::Kind kind_of(const std::string& k) {
  using K = SensorFault::Kind;
  if (k == "off") return K::kOff;
  if (k == "stuck") return K::kStuck;
  if (k == "garbage") return K::kGarbage;
  if (k == "wrong") return K::kWrong;
  if (k == "slow") return K::kSlow;
  if (k == "delayed") return K::kDelayed;
  if (k == "intermittent") return K::kIntermittent;
  throw std::invalid_argument("sensor fault: unknown kind '" + k + "'");
}

// index of name in the catalog's channel list of target
int channel_index(const std::string& target, const std::string& name) {
  for (const scenario::FaultTargetSpec& t : scenario::fault_catalog()) {
    if (t.target != target) continue;
    for (std::size_t i = 0; i < t.channels.size(); ++i) {
      if (t.channels[i] == name) return static_cast<int>(i);
    }
  }
  throw std::invalid_argument("sensor fault: unknown channel '" + name + "' of " + target);
}

}  // namespace

SensorFault::SensorFault(const scenario::FaultSpec& spec, std::uint64_t seed)
    : Fault(spec), kind_(kind_of(spec.kind)), seed_(seed) {
  target_ = -1;
  for (int i = 0; i < 4; ++i) {
    if (spec.target == kTargets[i]) target_ = i;
  }
  if (target_ < 0)
    throw std::invalid_argument("sensor fault: unknown target '" + spec.target + "'");
  channel_ = channel_index(spec.target, spec.channel);
  switch (kind_) {
    case Kind::kGarbage:
      own_range_ = spec.params.count("min") && spec.params.count("max");
      p1_ = spec.param("min", 0.0);
      p2_ = spec.param("max", 0.0);
      break;
    case Kind::kWrong:
      p1_ = spec.param("scale", 1.2);
      p2_ = spec.param("offset", 0.0);
      break;
    case Kind::kSlow:
      p1_ = 1.0 / spec.param("rate_hz", 10.0);  // update period [s]
      break;
    case Kind::kDelayed:
      p1_ = spec.param("delay_s", 0.1);
      ring_.resize(static_cast<std::size_t>(std::ceil(p1_ * kMaxControlRate_hz)) + 2);
      break;
    case Kind::kIntermittent:
      p1_ = spec.param("off_probability", 0.5);
      break;
    default:
      break;
  }
}

int SensorFault::gather(runtime::SensorSample& s,
                        std::array<Slot, kMaxChannelValues>& slots) const noexcept {
  int n = 0;
  auto add = [&slots, &n](double* v, double lo, double hi) { slots[n++] = Slot{v, lo, hi}; };
  control::Measurements& m = s.meas;
  switch (target_) {
    case 0:  // encoder: channel 0 all, 1 right, 2 left
      for (int w = 0; w < 2; ++w) {
        if (channel_ != 0 && channel_ != w + 1) continue;
        add(&m.wheel_angle_rad[w], -kGarbageWheelAngle_rad, kGarbageWheelAngle_rad);
        add(&m.wheel_speed_radps[w], -kGarbageWheelSpeed_radps, kGarbageWheelSpeed_radps);
      }
      break;
    case 1:  // ahrs: channel 0 all, 1 attitude, 2 gyro, 3 accel
      for (int k = 0; k < 3; ++k) {
        if (channel_ == 0 || channel_ == 1)
          add(&m.rpy_rad[k], -kGarbageAttitude_rad, kGarbageAttitude_rad);
      }
      for (int k = 0; k < 3; ++k) {
        if (channel_ == 0 || channel_ == 2)
          add(&m.gyro_body_radps[k], -kGarbageGyro_radps, kGarbageGyro_radps);
      }
      for (int k = 0; k < 3; ++k) {
        if (channel_ == 0 || channel_ == 3)
          add(&m.accel_body_mps2[k], -kGarbageAccel_mps2, kGarbageAccel_mps2);
      }
      break;
    case 2:  // range: channel 0 all, 1-4 one sensor
      for (int i = 0; i < 4; ++i) {
        if (channel_ == 0 || channel_ == i + 1)
          add(&s.safety.range_m[i], kGarbageRangeMin_m, kGarbageRangeMax_m);
      }
      break;
    default:  // temperature: channel 0 all, 1 right, 2 left
      for (int w = 0; w < 2; ++w) {
        if (channel_ == 0 || channel_ == w + 1)
          add(&s.safety.motor_temp_C[w], kGarbageTempMin_C, kGarbageTempMax_C);
      }
      break;
  }
  return n;
}

void SensorFault::record(double t_s, const std::array<Slot, kMaxChannelValues>& slots,
                         int n) noexcept {
  last_.t_s = t_s;
  for (int i = 0; i < n; ++i) last_.v[i] = *slots[i].value;
  have_last_ = true;
  if (ring_.empty()) return;
  ring_[written_ % ring_.size()] = last_;
  ++written_;
}

const SensorFault::Snapshot& SensorFault::delayed(double t_s) noexcept {
  // the newest snapshot at least delay_s old; read_ only moves forward
  const std::uint64_t cap = ring_.size();
  if (written_ > cap && read_ < written_ - cap) read_ = written_ - cap;
  const double want_s = t_s - p1_ + scenario::kFaultTimeEps_s;
  while (read_ + 1 < written_ && ring_[(read_ + 1) % cap].t_s <= want_s) ++read_;
  return ring_[read_ % cap];
}

void SensorFault::apply(deploy::PeriodIo& io) noexcept {
  if (!io.sample || (io.sample_ok && !*io.sample_ok)) return;
  std::array<Slot, kMaxChannelValues> slots{};
  const int n = gather(*io.sample, slots);
  const double t = io.t_s;
  const std::uint64_t period = period_++;
  const bool on = active(t);
  const bool onset = on && !was_active_;
  was_active_ = on;
  // stuck holds the last true values before the onset (the onset's own when there are none)
  const bool had_last = have_last_;
  if (onset) held_ = last_;
  record(t, slots, n);
  if (onset && !had_last) held_ = last_;
  if (!on) return;

  common::Sampler rng(seed_, period);
  switch (kind_) {
    case Kind::kOff:
      for (int i = 0; i < n; ++i) *slots[i].value = kNaN;
      break;
    case Kind::kStuck:
      for (int i = 0; i < n; ++i) *slots[i].value = held_.v[i];
      break;
    case Kind::kGarbage:
      for (int i = 0; i < n; ++i) {
        const double lo = own_range_ ? p1_ : slots[i].lo, hi = own_range_ ? p2_ : slots[i].hi;
        *slots[i].value = lo + (hi - lo) * rng.uniform01();
      }
      break;
    case Kind::kWrong:
      for (int i = 0; i < n; ++i) *slots[i].value = p1_ * *slots[i].value + p2_;
      break;
    case Kind::kSlow:
      if (onset || t >= next_update_s_ - scenario::kFaultTimeEps_s) {
        held_ = last_;
        next_update_s_ = (onset ? t : next_update_s_) + p1_;
        if (next_update_s_ <= t) next_update_s_ = t + p1_;
      }
      for (int i = 0; i < n; ++i) *slots[i].value = held_.v[i];
      break;
    case Kind::kDelayed: {
      const Snapshot& old = delayed(t);
      for (int i = 0; i < n; ++i) *slots[i].value = old.v[i];
      break;
    }
    case Kind::kIntermittent:
      if (rng.uniform01() < p1_) {
        for (int i = 0; i < n; ++i) *slots[i].value = kNaN;
      }
      break;
  }
  // the measurement's copy of the ranges follows the safety inputs
  if (target_ == 2) io.sample->meas.range_m = io.sample->safety.range_m;
}

}  // namespace wheeltwin::faults
