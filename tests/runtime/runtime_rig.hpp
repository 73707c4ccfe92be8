// Test rig of the runtime tests: a ChairController on the simulated hardware, stepped in
// simulated time (not real time), with helpers for the usual manoeuvres.
#pragma once

#include <gtest/gtest.h>

#include "wheeltwin/runtime/chair_controller.hpp"
#include "wheeltwin/runtime/simulated_hardware.hpp"

namespace wheeltwin::runtime::testing {

inline RuntimeConfig default_config() {
  return parse_config("", "(defaults)");
}

inline SimPlantParams plant_for(const RuntimeConfig& c) {
  SimPlantParams p;
  p.platform = c.loop.platform;
  p.motor = c.motor;
  return p;
}

/// Controller + simulated chair, stepped at the configured period in simulated time.
struct Rig {
  explicit Rig(const RuntimeConfig& c = default_config()) : config(c), sim(plant_for(c)) {
    EXPECT_EQ(controller.configure(config), control::Status::kOk);
  }

  /// One period at time t (default: the next period).
  const StepReport& step(const MotionCommand* cmd = nullptr) {
    t_s += controller.period_s();
    return step_at(t_s, cmd);
  }
  const StepReport& step_at(double t, const MotionCommand* cmd = nullptr) {
    t_s = t;
    const bool ok = sim.read(t, &sample);
    last = controller.step(sample, ok, cmd, t);
    sim.write(last.actuation);
    return last;
  }
  void run(double seconds, const MotionCommand* cmd = nullptr) {
    const int n = static_cast<int>(seconds / controller.period_s() + 0.5);
    for (int i = 0; i < n; ++i) step(cmd);
  }
  /// Past start-up with the joystick at neutral, then forward deflection y for seconds.
  void drive_manual(double y, double seconds) {
    sim.inputs().joystick.setZero();
    run(0.05);
    sim.inputs().joystick.y() = y;
    run(seconds);
  }

  RuntimeConfig config;
  SimulatedHardware sim;
  ChairController controller;
  SensorSample sample{};
  StepReport last{};
  double t_s = 0.0;
};

/// Scale of the randomised suites (environment WHEELTWIN_RUNTIME_SCALE, default 1).
inline double suite_scale() {
  const char* s = std::getenv("WHEELTWIN_RUNTIME_SCALE");
  return s ? std::atof(s) : 1.0;
}

inline int scaled(int n) {
  const int m = static_cast<int>(n * suite_scale());
  return m > 0 ? m : 1;
}

}  // namespace wheeltwin::runtime::testing
