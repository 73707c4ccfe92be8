#include "wheeltwin/control/models/plant_simulator.hpp"

#include <algorithm>
#include <cmath>

#include "wheeltwin/control/wheel_kinematics.hpp"

namespace wheeltwin::control::models {
namespace {

// indices of the integrated state
constexpr int kX = 0, kY = 1, kTh = 2, kPhiR = 3, kPhiL = 4, kModel = 5;

PlatformParams scaled(const PlatformParams& nominal, const PlantOptions& o) {
  PlatformParams p = nominal;
  p.m_kg = 2.0 * nominal.m_w_kg + o.mass_scale * (nominal.m_kg - 2.0 * nominal.m_w_kg);
  p.I_kgm2 = o.inertia_scale * nominal.I_kgm2;
  return p;
}

Eigen::Vector2d loads(const PlatformParams& plant, const PlantOptions& o) {
  if (o.normal_load_N.cwiseAbs().maxCoeff() > 0.0) return o.normal_load_N;
  return static_normal_loads(plant, o.caster_wheelbase_m);
}

}  // namespace

PlantSimulator::PlantSimulator(const PlatformParams& nominal, const PlantOptions& options)
    : opt_(options),
      plant_(scaled(nominal, options)),
      no_slip_(plant_),
      slip_(plant_, options.tyre, loads(plant_, options)) {}

void PlantSimulator::reset(const Eigen::Vector3d& pose_P, const Eigen::Vector2d& eta,
                           double t_s) noexcept {
  s_.setZero();
  s_.head<3>() = pose_P;
  SlipModel::State x = SlipModel::State::Zero();
  x.segment<2>(SlipModel::kWheelR) = wheel_speeds_radps(plant_, eta);
  x[SlipModel::kYawRate] = eta.y();
  x[SlipModel::kSpeed] = eta.x();
  s_.tail<6>() = x;
  pose_ = pose_P;
  th0_ = pose_P.z();
  t_s_ = t_s;
  tau_Nm_.setZero();
}

PlantSimulator::Full PlantSimulator::derivative(const Full& s,
                                                const Eigen::Vector2d& tau_Nm) const noexcept {
  Full ds = Full::Zero();
  const SlipModel::State x = s.tail<6>();
  Eigen::Vector2d eta(x[SlipModel::kSpeed], x[SlipModel::kYawRate]);

  // model: slip dynamics, or no-slip body dynamics with rolling wheels
  if (opt_.kind == PlantKind::kSlip) {
    ds.tail<6>() = slip_.xdot(x, tau_Nm, opt_.theta);
    ds.segment<2>(kPhiR) = x.head<2>();
  } else {
    const Eigen::Vector2d a = no_slip_.eta_dot(eta, tau_Nm);
    ds[kModel + SlipModel::kSpeed] = a.x();
    ds[kModel + SlipModel::kYawRate] = a.y();
    ds.segment<2>(kModel + SlipModel::kWheelR) = wheel_speeds_radps(plant_, a);
    ds.segment<2>(kPhiR) = wheel_speeds_radps(plant_, eta);
  }

  // pose kinematics of P
  const double th = s[kTh];
  ds[kX] = eta.x() * std::cos(th);
  ds[kY] = eta.x() * std::sin(th);
  ds[kTh] = eta.y();
  return ds;
}

double PlantSimulator::stiffness_per_s() const noexcept {
  if (opt_.kind != PlantKind::kSlip) return 0.0;
  // fastest tyre mode: wheel against the contact damping plus the bristle relaxation
  const SlipModel::State x = s_.tail<6>();
  const Eigen::Vector2d vs = slip_.slip_speed(x);
  const lugre::Params& t = opt_.tyre;
  double rate = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double damping = plant_.r_m * plant_.r_m * slip_.normal_load_N()[i] *
                           (t.sigma1_s_per_m + t.sigma2_s_per_m) / plant_.I_w_kgm2;
    const double relax = opt_.theta[i] * t.sigma0_per_m * std::abs(vs[i]) / lugre::g(t, vs[i]);
    rate = std::max(rate, damping + relax);
  }
  return rate;
}

void PlantSimulator::advance(const Eigen::Vector2d& tau_Nm, double duration_s) noexcept {
  tau_Nm_ = tau_Nm;
  const int n = std::max(1, static_cast<int>(std::ceil(duration_s / opt_.step_s - 1e-9)));
  const double h_max = duration_s / n;
  double t = 0.0;
  // classic RK4 with the torque held; steps shortened so that h x stiffness <= 1 (RK4 is
  // stable to 2.78), which matters only while a wheel slides fast
  while (t < duration_s - 1e-12) {
    const double rate = stiffness_per_s();
    double h = std::min(h_max, duration_s - t);
    if (rate * h > kMaxStiffStep) h = std::max(kMaxStiffStep / rate, 1e-7);
    const Full k1 = derivative(s_, tau_Nm);
    const Full k2 = derivative(s_ + 0.5 * h * k1, tau_Nm);
    const Full k3 = derivative(s_ + 0.5 * h * k2, tau_Nm);
    const Full k4 = derivative(s_ + h * k3, tau_Nm);
    s_ += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    t += h;
  }
  t_s_ += duration_s;
  pose_ = s_.head<3>();
}

Eigen::Vector2d PlantSimulator::eta() const noexcept {
  return {s_[kModel + SlipModel::kSpeed], s_[kModel + SlipModel::kYawRate]};
}

Eigen::Vector2d PlantSimulator::wheel_speed_radps() const noexcept {
  return s_.segment<2>(kModel + SlipModel::kWheelR);
}

SlipModel::State PlantSimulator::slip_state() const noexcept {
  return s_.tail<6>();
}

Measurements PlantSimulator::measurements() const noexcept {
  Measurements m;
  m.t_s = t_s_;
  m.wheel_angle_rad = s_.segment<2>(kPhiR);
  m.wheel_speed_radps = wheel_speed_radps();
  const Full ds = derivative(s_, tau_Nm_);
  const Eigen::Vector2d e = eta();
  m.accel_body_mps2 = {ds[kModel + SlipModel::kSpeed], e.x() * e.y(), plant_.g_mps2};
  m.gyro_body_radps = {0.0, 0.0, e.y()};
  m.rpy_rad = {0.0, 0.0, pose_.z() - th0_};
  return m;
}

Oracle PlantSimulator::oracle() const noexcept {
  Oracle o;
  o.pose_P = pose_;
  o.eta = eta();
  o.bristle_m = s_.tail<2>();
  o.normal_load_N = slip_.normal_load_N();
  o.theta = opt_.theta;
  return o;
}

ClosedLoopResult run_closed_loop(ControlLoop& loop, const ReferenceTrajectory& ref,
                                 PlantSimulator& plant, double duration_s,
                                 const StepCallback& on_step) {
  ClosedLoopResult result;
  const double dt = 1.0 / loop.config().rate_hz;
  const int n = static_cast<int>(std::lround(duration_s / dt));
  for (int k = 0; k < n; ++k) {
    // one control period: sense, control, record, actuate
    const Measurements meas = plant.measurements();
    const Oracle oracle = plant.oracle();
    const Reference r = ref.at(plant.t_s());
    const Command cmd = loop.step(meas, &oracle, r);
    ++result.steps;
    if (!is_usable(cmd.status)) {
      if (result.error_steps == 0) result.first_error = cmd.status;
      ++result.error_steps;
    }
    if (on_step) on_step(plant.t_s(), r, cmd, plant);
    plant.advance(cmd.torque_Nm, dt);
  }
  return result;
}

}  // namespace wheeltwin::control::models
