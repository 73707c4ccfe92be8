// The configuration the twin generates for the HIL controller reads back, through the
// runtime's own loader, to exactly the configuration the twin resolved.
#include <gtest/gtest.h>

#include "wheeltwin/deploy/config_writer.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::deploy {
namespace {

using wheeltwin::testing::absolute;

TEST(ConfigWriter, GeneratedConfigurationReadsBackBitIdentically) {
  runtime::RuntimeConfig c = runtime::parse_config("", "(defaults)");
  // values without a short decimal form, and a link set-up like the HIL one
  c.law = "kanayama";
  c.gains = control::GainSet{};
  c.gains.set("k_y", 1.0 / 3.0);
  c.loop.platform.m_kg = 196.61234567890123;
  c.loop.platform.d_m = 0.1 / 7.0;
  c.loop.torque_limit_Nm = 59.9;
  c.motor.back_emf_Vsprad = 1.6000000000000001;
  c.safety.obstacle_stop_m = 0.45;
  c.sensors.yaw_tolerance_rad = 1.0 / 30.0;
  c.backend = runtime::Backend::kLink;
  c.key_file = "/tmp/wheeltwin-hil-x/link.key";
  c.host_link.bind_port = 40001;
  c.host_link.peer_port = 40002;
  c.chair_link.bind_port = 40003;
  c.chair_link.peer_port = 40004;
  c.local_reset = {false, "/run/wheeltwin/reset", "/sys/class/gpio/gpio17/value", true};

  const runtime::RuntimeConfig b = runtime::parse_config(config_yaml(c), "generated.yaml");
  EXPECT_EQ(b.law, c.law);
  ASSERT_EQ(b.gains.size(), 1u);
  EXPECT_WITHIN(b.gains.get("k_y", 0.0), 1.0 / 3.0, absolute(0.0));
  EXPECT_WITHIN(b.loop.platform.m_kg, c.loop.platform.m_kg, absolute(0.0));
  EXPECT_WITHIN(b.loop.platform.d_m, c.loop.platform.d_m, absolute(0.0));
  EXPECT_WITHIN(b.loop.platform.I_w_kgm2, c.loop.platform.I_w_kgm2, absolute(0.0));
  EXPECT_WITHIN(b.loop.torque_limit_Nm, 59.9, absolute(0.0));
  EXPECT_WITHIN(b.loop.max_input_age_s, c.loop.max_input_age_s, absolute(0.0));
  EXPECT_WITHIN(b.motor.back_emf_Vsprad, c.motor.back_emf_Vsprad, absolute(0.0));
  EXPECT_WITHIN(b.motor.current_limit_A, c.motor.current_limit_A, absolute(0.0));
  EXPECT_WITHIN(b.safety.obstacle_stop_m, 0.45, absolute(0.0));
  EXPECT_WITHIN(b.safety.joystick_neutral, c.safety.joystick_neutral, absolute(0.0));
  EXPECT_WITHIN(b.safety.yaw_emergency_decel_radps2, c.safety.yaw_emergency_decel_radps2,
                absolute(0.0));
  EXPECT_WITHIN(b.sensors.yaw_tolerance_rad, 1.0 / 30.0, absolute(0.0));
  EXPECT_WITHIN(b.sensors.timestamp_jitter_s, c.sensors.timestamp_jitter_s, absolute(0.0));
  EXPECT_EQ(b.backend, runtime::Backend::kLink);
  EXPECT_EQ(b.key_file, c.key_file);
  EXPECT_EQ(b.host_link.bind_port, 40001);
  EXPECT_EQ(b.host_link.peer_port, 40002);
  EXPECT_EQ(b.chair_link.bind_port, 40003);
  EXPECT_EQ(b.chair_link.peer_port, 40004);
  EXPECT_EQ(b.chair_link.session.key_id, c.chair_link.session.key_id);
  EXPECT_WITHIN(b.host_link.session.max_age_s, c.host_link.session.max_age_s, absolute(0.0));
  EXPECT_FALSE(b.local_reset.console);
  EXPECT_EQ(b.local_reset.fifo, c.local_reset.fifo);
  EXPECT_EQ(b.local_reset.gpio_value, c.local_reset.gpio_value);
  EXPECT_TRUE(b.local_reset.gpio_active_low);
}

}  // namespace
}  // namespace wheeltwin::deploy
