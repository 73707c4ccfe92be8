#include "wheeltwin/sim/sensor_chain.hpp"

#include "wheeltwin/sim/sensors.hpp"

namespace wheeltwin::sim {
namespace {

void wheel_angles(const mjData* d, const model::ChairIds& ids, double out[2]) noexcept {
  for (int i = 0; i < 2; ++i) out[i] = d->qpos[ids.wheel_qpos[i]];
}

}  // namespace

void SensorChain::configure(const scenario::SensorSpec& spec, const mjModel* m,
                            const model::ChairIds& ids, std::uint64_t seed) {
  ideal_ = spec.ideal();
  dt_s_ = m->opt.timestep;
  if (ideal_) return;
  const CounterRng rng(sensor_stream_seed(seed));
  encoders_.configure(spec.encoder, dt_s_, rng);
  imu_.configure(spec.gyro, spec.accel, spec.ahrs, dt_s_, m->opt.gravity, rng);
  ultrasound_.configure(spec.ultrasound, m, ids, dt_s_, rng);
  temperature_.configure(spec.temperature, rng);
}

void SensorChain::reset(const mjModel* m, const mjData* d, const model::ChairIds& ids) noexcept {
  (void)m;
  if (ideal_) return;
  double q[2];
  wheel_angles(d, ids, q);
  encoders_.reset(q);
  const mjtNum* s = d->sensordata;
  imu_.reset(s + ids.imu_gyro, s + ids.imu_accel, s + ids.imu_quat);
  ultrasound_.reset();
  temperature_.reset();
}

bool SensorChain::needs_sensor_stage(long step) const noexcept {
  // the rangers cast their own rays on the kinematics, which every step computes
  return !ideal_ && imu_.samples_at(step);
}

void SensorChain::after_step(const mjModel* m, const mjData* d, const model::ChairIds& ids,
                             long step) noexcept {
  if (ideal_) return;
  const double t_start = static_cast<double>(step) * dt_s_;
  if (imu_.samples_at(step)) {
    const mjtNum* s = d->sensordata;
    imu_.sample(t_start, s + ids.imu_gyro, s + ids.imu_accel, s + ids.imu_quat);
  }
  if (ultrasound_.ranges_at(step)) ultrasound_.sample(m, d, step);
  if (encoders_.latches_after(step)) {
    double q[2];
    wheel_angles(d, ids, q);
    encoders_.latch(q);
  }
}

control::Measurements SensorChain::read(const mjModel* m, const mjData* d,
                                        const model::ChairIds& ids, double t_s,
                                        double start_yaw_rad) const noexcept {
  if (ideal_) return read_measurements(m, d, ids, t_s, start_yaw_rad);
  control::Measurements out;
  out.t_s = t_s;
  for (int i = 0; i < 2; ++i) {
    out.wheel_angle_rad[i] = encoders_.angle_rad(i);
    out.wheel_speed_radps[i] = encoders_.speed_radps(i);
  }
  const ImuSample& s = imu_.read(t_s);
  out.gyro_body_radps = s.gyro_radps;
  out.accel_body_mps2 = s.accel_mps2;
  out.rpy_rad = s.rpy_rad;
  for (int i = 0; i < 4; ++i) out.range_m[i] = ultrasound_.range_m(i);
  return out;
}

double SensorChain::motor_temperature_C(int i, double true_C, double t_s) const noexcept {
  return ideal_ ? true_C : temperature_.read(i, true_C, t_s);
}

}  // namespace wheeltwin::sim
