// The host's log: what each period sent and received reads back from the file, column by
// column, with the supervisor's events derived from the fault bits.
#include "wheeltwin/host/host_log.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "wheeltwin/runtime/log_reader.hpp"
#include "wheeltwin/runtime/safety_supervisor.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::host {
namespace {

using testing::absolute;

TEST(HostLog, EachPeriodsMessageAndTelemetryReadBackWithTheFaultEvents) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("host_log_" + std::to_string(::getpid()) + ".wtlog");
  HostLog log;
  std::string error;
  ASSERT_TRUE(log.open(file.string(), {{"source", "host"}}, &error)) << error;

  runtime::TelemetryPayload tel;
  tel.v_mps = 0.25;
  tel.mode = 1;
  tel.faults = runtime::kFaultWatchdog;
  runtime::SessionCounters counters;
  counters.accepted = 7;
  counters.rejected_parse = 2;
  HostMessage cmd;
  cmd.command = {0.4, -0.1};
  HostPeriod p;
  p.t_s = 1.0;
  p.drive_t_s = 0.5;
  p.phase = 1;
  p.message = &cmd;
  p.telemetry = &tel;
  p.telemetry_fresh = true;
  p.counters = &counters;
  log.observe(p);
  // a reference frame, and the watchdog cleared
  runtime::ReferencePayload f;
  f.count = 2;
  f.flags = runtime::ReferencePayload::kFlagFinal;
  f.samples[1] = {2.0, 1.5, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0};
  HostMessage ref;
  ref.frames = std::span<const runtime::ReferencePayload>(&f, 1);
  tel.faults = 0;
  p.t_s = 1.005;
  p.message = &ref;
  log.observe(p);
  EXPECT_NE(log.close().find("2 records written, 0 lost"), std::string::npos);

  const runtime::flightlog::LogData d = runtime::flightlog::read_log(file.string());
  std::filesystem::remove(file);
  ASSERT_EQ(d.records(), 2u);
  EXPECT_EQ(d.channels.size(), HostLog::channels().size());
  auto at = [&d](std::size_t k, const char* name) {
    const int c = d.channel(name);
    EXPECT_GE(c, 0) << name;
    return c < 0 ? NAN : d.at(k, static_cast<std::size_t>(c));
  };
  EXPECT_WITHIN(at(0, "t_s"), 1.0, absolute(0.0));
  EXPECT_WITHIN(at(0, "sent"), 1.0, absolute(0.0));
  EXPECT_WITHIN(at(0, "cmd_v_mps"), 0.4, absolute(0.0));
  EXPECT_WITHIN(at(0, "cmd_w_radps"), -0.1, absolute(0.0));
  EXPECT_WITHIN(at(0, "tel_v_mps"), 0.25, absolute(0.0));
  EXPECT_WITHIN(at(0, "faults_raised"), runtime::kFaultWatchdog, absolute(0.0));
  EXPECT_WITHIN(at(0, "rx_accepted"), 7.0, absolute(0.0));
  EXPECT_WITHIN(at(0, "rx_rejected"), 2.0, absolute(0.0));
  EXPECT_WITHIN(at(1, "sent"), 2.0, absolute(0.0));
  EXPECT_WITHIN(at(1, "ref_t_s"), 2.0, absolute(0.0));
  EXPECT_WITHIN(at(1, "ref_x_m"), 1.5, absolute(0.0));
  EXPECT_WITHIN(at(1, "ref_final"), 1.0, absolute(0.0));
  EXPECT_WITHIN(at(1, "faults_cleared"), runtime::kFaultWatchdog, absolute(0.0));
  EXPECT_TRUE(std::isnan(at(1, "cmd_v_mps")));
}

}  // namespace
}  // namespace wheeltwin::host
