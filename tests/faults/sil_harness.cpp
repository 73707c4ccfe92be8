#include "sil_harness.hpp"

#include <stdexcept>
#include <string>

namespace wheeltwin::faults::test {
namespace {

// the fault hook, then a note of the period (the report read is that of the period before)
class ObservingHook final : public deploy::FaultHook {
 public:
  ObservingHook(deploy::FaultHook* inner, const deploy::SilRuntime& sil,
                const deploy::DeployedDriver* const& driver, std::vector<PeriodTrace>& out)
      : inner_(inner), sil_(sil), driver_(driver), out_(out) {}
  void apply(deploy::PeriodIo& io) noexcept override {
    if (inner_) inner_->apply(io);
    if (!out_.empty()) {
      // complete the previous period with what the runtime decided in it
      PeriodTrace& prev = out_.back();
      prev.safety = sil_.last_report().safety;
      prev.actuation = sil_.last_report().actuation;
      prev.latched = sil_.controller().supervisor().over_temperature_latched();
    }
    if (out_.size() == out_.capacity()) return;
    PeriodTrace p;
    p.t_s = io.t_s;
    p.estop = io.sample && io.sample->safety.estop;
    p.command_sent = io.command_sent && *io.command_sent;
    if (driver_) p.motor_temp_C = driver_->io().thermal().temperature_C();
    out_.push_back(p);
  }

 private:
  deploy::FaultHook* inner_;
  const deploy::SilRuntime& sil_;
  const deploy::DeployedDriver* const& driver_;
  std::vector<PeriodTrace>& out_;
};

// the recorder, and a count of chair-obstacle contacts at each log instant
class ContactSink final : public sim::SampleSink {
 public:
  ContactSink(run::Recorder& rec, const sim::Simulation& sim, std::uint64_t& contacts)
      : rec_(rec), sim_(sim), contacts_(contacts) {
    const mjModel* m = sim.model();
    for (int g = 0; g < m->ngeom; ++g) {
      const char* name = mj_id2name(m, mjOBJ_GEOM, g);
      if (name && std::string(name).rfind("obstacle_", 0) == 0) obstacle_geoms_.push_back(g);
    }
  }
  void record(const sim::Sample& sample) noexcept override {
    rec_.record(sample);
    const mjData* d = sim_.data();
    for (int i = 0; i < d->ncon; ++i) {
      for (int g : obstacle_geoms_) {
        if (d->contact[i].geom1 == g || d->contact[i].geom2 == g) ++contacts_;
      }
    }
  }

 private:
  run::Recorder& rec_;
  const sim::Simulation& sim_;
  std::uint64_t& contacts_;
  std::vector<int> obstacle_geoms_;
};

}  // namespace

ObservedRun run_observed(const scenario::Scenario& s) {
  if (s.deploy.mode != scenario::DeployMode::kSil)
    throw std::runtime_error("run_observed: needs deploy.mode sil");
  ObservedRun out;
  const model::ChairModel plant = run::load_plant(s);
  const runtime::RuntimeConfig config = deploy::deployed_config(s);
  out.limits = config.safety;
  deploy::SilRuntime sil;
  std::string error;
  if (!sil.configure(config, &error)) throw std::runtime_error(error);

  sim::Simulation sim(plant, contact::make_contact_model(s.road, plant), sim::PhysicsSettings{});
  const auto reference = run::make_reference(s);
  const auto faults = make_fault_hook(s.faults, s.seed);
  out.periods.reserve(static_cast<std::size_t>(s.duration_s * s.controller.rate_hz) + 4);
  const deploy::DeployedDriver* driver_ptr = nullptr;
  ObservingHook hook(faults.get(), sil, driver_ptr, out.periods);
  const deploy::ChairIoParams io{config.motor, runtime::MotorThermalParams{}};
  deploy::DeployedDriver driver(sim, io, sil, &hook);
  driver_ptr = &driver;

  run::Recorder rec;
  rec.reserve(static_cast<std::size_t>(s.duration_s * s.log.rate_hz) + 4, plant.model->nq);
  ContactSink sink(rec, sim, out.obstacle_contacts);
  if (!sim.reset(s.initial_pose.x_m, s.initial_pose.y_m, s.initial_pose.heading_rad).ok)
    throw std::runtime_error("settling diverged");
  if (!driver.prepare(&error)) throw std::runtime_error(error);
  const sim::TwinSchedule schedule{s.duration_s, s.controller.rate_hz, s.log.rate_hz};
  out.twin = sim::run_twin(sim, driver, *reference, schedule, sink);
  if (!out.periods.empty()) {
    out.periods.back().safety = sil.last_report().safety;
    out.periods.back().actuation = sil.last_report().actuation;
    out.periods.back().latched = sil.controller().supervisor().over_temperature_latched();
  }
  out.rows = rec.rows();
  return out;
}

double stopping_distance_from(const std::vector<run::Row>& rows, double t_s) {
  run::MetricLimits lim;
  lim.stop_from_s = t_s;
  return run::compute_metrics(rows, lim).stopping_distance_m;
}

std::filesystem::path fault_scenario(const char* name) {
  return std::filesystem::path(WHEELTWIN_SOURCE_DIR) / "scenarios" / "faults" / name;
}

}  // namespace wheeltwin::faults::test
