// The flight recorder and its log format: crash safety (a cut at every byte), damage
// detection (a flipped byte at every offset), lost-record accounting, rotation, the header,
// and a record path that allocates nothing.
#include <gtest/gtest.h>
#include <sodium.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "runtime_rig.hpp"
#include "wheeltwin/runtime/flight_recorder.hpp"
#include "wheeltwin/runtime/log_reader.hpp"
#include "wheeltwin/runtime/log_summary.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::runtime {
namespace {

namespace fs = std::filesystem;
using namespace flightlog;
using wheeltwin::testing::absolute;

// a fresh directory per test
fs::path scratch_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("wheeltwin-flightlog-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<std::uint8_t> file_bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// a log of n periods of the runtime on the simulated chair, driven forward after start-up
fs::path write_runtime_log(const fs::path& path, int n, const WriterOptions& options = {}) {
  testing::Rig rig;
  FlightRecorder rec;
  std::string error;
  EXPECT_TRUE(
      rec.open(path.string(), runtime_identity(rig.config), runtime_channels(), options, &error))
      << error;
  rig.sim.inputs().joystick.setZero();
  for (int k = 0; k < n; ++k) {
    if (k == 10) rig.sim.inputs().joystick.y() = 0.5;
    rig.step();
    PeriodRecord r;
    fill_period(rig.controller, rig.last, rig.sample, true, nullptr, &r);
    r.timing.t_s = rig.t_s;
    r.timing.cycle = static_cast<std::uint64_t>(k);
    rec.record(r);
  }
  rec.close();
  return path;
}

TEST(FlightLog, Crc32MatchesTheIeeeCheckValue) {
  const char text[] = "123456789";
  EXPECT_EQ(crc32(text, 9), 0xCBF43926u);
}

TEST(FlightLog, HeaderCarriesConfigGainsTheirHashesAndTheBuildId) {
  const RuntimeConfig c = load_config(WHEELTWIN_CONFIG_DIR "/chair.yaml");
  const fs::path dir = scratch_dir("header");
  testing::Rig rig(c);
  FlightRecorder rec;
  std::string error;
  ASSERT_TRUE(
      rec.open((dir / "a.wtlog").string(), runtime_identity(c), runtime_channels(), {}, &error));
  rec.close();
  const LogData d = read_log((dir / "a.wtlog").string());
  std::ifstream f(WHEELTWIN_CONFIG_DIR "/chair.yaml");
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(d.meta_value("config"), text);
  EXPECT_EQ(d.meta_value("source"), "runtime");
  EXPECT_EQ(d.meta_value("build_id"), build_id());
  EXPECT_NE(d.meta_value("build_id"), "");
  EXPECT_NE(d.meta_value("gains").find("k_x: 1.5\n"), std::string::npos);
  // BLAKE2b-256 of the empty string (RFC 7693 parameters), then the config's own hash
  EXPECT_EQ(blake2b256_hex(""), "0e5751c026e543b2e8ab2eb06099daa1d1e5df47778f7787faab45cdf12fe3a8");
  EXPECT_EQ(d.meta_value("config_blake2b256"), blake2b256_hex(text));
  EXPECT_EQ(d.meta_value("gains_blake2b256"), blake2b256_hex(d.meta_value("gains")));
  EXPECT_EQ(d.channels.size(), runtime_channels().size());
  EXPECT_TRUE(d.clean_end);
  EXPECT_EQ(d.records(), 0u);
}

TEST(FlightLog, ChannelsAndTypesComeFromTheFileNotFromCompiledLayout) {
  const fs::path p = scratch_dir("types") / "t.wtlog";
  LogWriter w;
  std::string error;
  const std::vector<ChannelSpec> ch = {
      {"a", "-", ChannelType::kU8},  {"b", "-", ChannelType::kI32}, {"c", "-", ChannelType::kU32},
      {"d", "-", ChannelType::kU64}, {"e", "m", ChannelType::kF32}, {"f", "s", ChannelType::kF64}};
  ASSERT_TRUE(w.open(p.string(), {{"k", "v"}}, ch, {}, &error)) << error;
  std::vector<std::uint8_t> payload(w.payload_bytes());
  const double values[] = {200, -7, 4000000000.0, 1e15, 0.25, 1.0 / 3.0};
  std::uint8_t* q = payload.data();
  for (std::size_t i = 0; i < ch.size(); ++i) {
    put_value(ch[i].type, values[i], q);
    q += type_size(ch[i].type);
  }
  ASSERT_TRUE(w.push(payload.data()));
  w.close();
  const LogData d = read_log(p.string());
  ASSERT_EQ(d.records(), 1u);
  ASSERT_EQ(d.channels.size(), ch.size());
  for (std::size_t i = 0; i < ch.size(); ++i) {
    EXPECT_EQ(d.channels[i].name, ch[i].name);
    EXPECT_EQ(d.channels[i].type, ch[i].type);
    EXPECT_WITHIN(d.at(0, i), values[i], absolute(0.0));
  }
  EXPECT_EQ(d.meta_value("k"), "v");
}

TEST(FlightLog, AFileCutAtEveryByteReadsBackToItsLastWholeRecord) {
  const fs::path p = write_runtime_log(scratch_dir("cut") / "full.wtlog", 24);
  const std::vector<std::uint8_t> bytes = file_bytes(p);
  const LogData full = parse_log(bytes, "full");
  ASSERT_EQ(full.records(), 24u);
  ASSERT_TRUE(full.clean_end);
  const std::size_t rec = kRecordOverhead + payload_bytes(full.channels);
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    const std::span<const std::uint8_t> part(bytes.data(), cut);
    if (cut < full.header_bytes) {
      try {
        parse_log(part, "cut");
        ADD_FAILURE() << "a header cut at " << cut << " read without an error";
      } catch (const LogError& e) {
        EXPECT_NE(std::string(e.what()).find("truncated header"), std::string::npos)
            << cut << ": " << e.what();
      }
      continue;
    }
    const LogData d = parse_log(part, "cut");
    const std::size_t whole = std::min<std::size_t>((cut - full.header_bytes) / rec, 24);
    ASSERT_EQ(d.records(), whole) << "cut at " << cut;
    EXPECT_EQ(d.crc_errors, 0u) << "cut at " << cut;
    EXPECT_EQ(d.trailing_bytes, cut - full.header_bytes - whole * rec) << "cut at " << cut;
    EXPECT_FALSE(d.clean_end);
    for (std::size_t i = 0; i < d.values.size(); ++i) {
      ASSERT_TRUE(d.values[i] == full.values[i] ||
                  (std::isnan(d.values[i]) && std::isnan(full.values[i])));
    }
  }
}

TEST(FlightLog, AFlippedByteReadsToThatRecordAndReportsTheCrcError) {
  const fs::path p = write_runtime_log(scratch_dir("flip") / "full.wtlog", 12);
  const std::vector<std::uint8_t> bytes = file_bytes(p);
  const LogData full = parse_log(bytes, "full");
  ASSERT_EQ(full.records(), 12u);
  const std::size_t rec = kRecordOverhead + payload_bytes(full.channels);
  const std::size_t n_ch = full.channels.size();
  for (std::size_t at = 0; at < bytes.size(); ++at) {
    std::vector<std::uint8_t> damaged = bytes;
    damaged[at] ^= 0x5A;
    if (at < full.header_bytes) {
      EXPECT_THROW(parse_log(damaged, "flip"), LogError) << "header byte " << at;
      continue;
    }
    const LogData d = parse_log(damaged, "flip");
    const std::size_t hit = (at - full.header_bytes) / rec;  // 12: the end record
    ASSERT_EQ(d.crc_errors, 1u) << "byte " << at;
    ASSERT_EQ(d.problems.size(), 1u);
    EXPECT_EQ(d.records(), hit < 12 ? 11u : 12u) << "byte " << at;
    EXPECT_EQ(d.clean_end, hit < 12) << "byte " << at;
    // every record but the damaged one, in order, with its values
    std::size_t row = 0;
    for (std::size_t k = 0; k < 12; ++k) {
      if (k == hit) continue;
      ASSERT_EQ(d.seq[row], full.seq[k]) << "byte " << at;
      for (std::size_t c = 0; c < n_ch; ++c) {
        const double a = d.at(row, c), b = full.at(k, c);
        ASSERT_TRUE(a == b || (std::isnan(a) && std::isnan(b)));
      }
      ++row;
    }
  }
}

TEST(FlightLog, AnotherFormatVersionOrAnotherFileIsRefusedByName) {
  const fs::path dir = scratch_dir("version");
  std::vector<std::uint8_t> bytes = file_bytes(write_runtime_log(dir / "v.wtlog", 2));
  bytes[8] = 2;
  try {
    parse_log(bytes, "v.wtlog");
    ADD_FAILURE() << "version 2 was read";
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find("v.wtlog: format version 2; this build reads version 1"),
              std::string::npos)
        << e.what();
  }
  const std::string text = "controller:\n  type: kanayama\n";
  const std::vector<std::uint8_t> yaml(text.begin(), text.end());
  EXPECT_THROW(parse_log(yaml, "chair.yaml"), LogError);
  EXPECT_THROW(read_log((dir / "missing.wtlog").string()), LogError);
}

TEST(FlightLog, TheRecordPathAllocatesNothing) {
  testing::Rig rig;
  FlightRecorder rec;
  std::string error;
  ASSERT_TRUE(rec.open((scratch_dir("alloc") / "a.wtlog").string(), runtime_identity(rig.config),
                       runtime_channels(), {}, &error));
  rig.drive_manual(0.5, 0.1);
  LoopStats stats;
  PeriodRecord r;
  wheeltwin::testing::AllocationCounter count;
  for (int k = 0; k < 2000; ++k) {
    rig.step();
    fill_period(rig.controller, rig.last, rig.sample, true, nullptr, &r);
    r.timing = period_timing(rig.t_s, rig.t_s, stats);
    rec.record(r);
  }
  EXPECT_EQ(count.count(), 0u);
  rec.close();
  EXPECT_EQ(rec.writer().records_written() + rec.writer().records_lost(), 2000u);
}

TEST(FlightLog, AFullRingDropsRecordsCountsThemAndTheCountIsInTheLog) {
  const fs::path p = scratch_dir("lost") / "l.wtlog";
  LogWriter w;
  std::string error;
  WriterOptions o;
  o.ring_records = 16;
  ASSERT_TRUE(w.open(p.string(), {}, {{"i", "-", ChannelType::kU64}}, o, &error));
  std::uint8_t payload[8];
  std::uint64_t refused = 0;
  const std::uint64_t n = 200000;
  for (std::uint64_t i = 0; i < n; ++i) {
    put_u64(payload, i);
    refused += w.push(payload) ? 0 : 1;
  }
  w.close();
  ASSERT_GT(refused, 0u) << "the producer never outran a 16-record ring";
  EXPECT_EQ(w.records_lost(), refused);
  const LogData d = read_log(p.string());
  EXPECT_EQ(d.records() + refused, n);
  EXPECT_EQ(d.lost_reported, refused);
  // the first record is never dropped (the ring starts empty), so every loss is a gap
  EXPECT_EQ(d.seq_gaps + (n - 1 - d.seq.back()), refused);
  for (std::size_t i = 0; i < d.records(); ++i)
    ASSERT_EQ(d.at(i, 0), static_cast<double>(d.seq[i]));
}

TEST(FlightLog, RotationCapsTheFileSizeAndKeepsTheNewestFiles) {
  const fs::path dir = scratch_dir("rotate");
  WriterOptions o;
  o.max_file_mb = 8.0 / 1024.0;  // 8 KiB
  o.max_files = 3;
  testing::Rig rig;
  FlightRecorder rec;
  std::string error;
  ASSERT_TRUE(rec.open((dir / "r.wtlog").string(), runtime_identity(rig.config), runtime_channels(),
                       o, &error));
  PeriodRecord r;
  for (int k = 0; k < 200; ++k) {
    rig.step();
    fill_period(rig.controller, rig.last, rig.sample, true, nullptr, &r);
    r.timing.cycle = static_cast<std::uint64_t>(k);
    rec.record(r);
  }
  rec.close();
  const std::vector<std::string> files = rec.writer().files();
  ASSERT_EQ(files.size(), 3u);
  std::size_t on_disk = 0;
  for (const auto& e : fs::directory_iterator(dir)) on_disk += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(on_disk, 3u);
  // each file stands alone, within the cap, and the kept files continue one another
  std::uint64_t next = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    EXPECT_LE(fs::file_size(files[i]), 8u * 1024u) << files[i];
    const LogData d = read_log(files[i]);
    ASSERT_GT(d.records(), 0u);
    EXPECT_TRUE(d.clean_end);
    if (i > 0) {
      EXPECT_EQ(d.seq.front(), next) << files[i];
    }
    next = d.seq.back() + 1;
    EXPECT_EQ(d.meta_value("config_blake2b256"), blake2b256_hex(rig.config.config_text));
  }
  EXPECT_EQ(next, 200u);
  EXPECT_EQ(fs::path(files.front()).filename().string().substr(0, 2), "r-");
  EXPECT_EQ(fs::path(files.back()).extension(), ".wtlog");
}

TEST(FlightLog, TheRecordHoldsWhatThePeriodDecided) {
  const fs::path p = write_runtime_log(scratch_dir("content") / "c.wtlog", 300);
  const LogData d = read_log(p.string());
  ASSERT_EQ(d.records(), 300u);
  const int v = d.channel("setpoint_v_mps"), pwm = d.channel("pwm_r"),
            drive = d.channel("drive_enable"), faults = d.channel("faults"),
            raised = d.channel("faults_raised"), cleared = d.channel("faults_cleared"),
            est_v = d.channel("est_v_mps");
  ASSERT_GE(v, 0);
  ASSERT_GE(est_v, 0);
  // the start-up fault clears once, as an event, and the chair then drives at 0.5 m/s
  std::size_t startup_cleared = 0;
  for (std::size_t i = 0; i < d.records(); ++i) {
    const auto f = static_cast<std::uint32_t>(d.at(i, static_cast<std::size_t>(faults)));
    const auto c = static_cast<std::uint32_t>(d.at(i, static_cast<std::size_t>(cleared)));
    const auto r = static_cast<std::uint32_t>(d.at(i, static_cast<std::size_t>(raised)));
    EXPECT_EQ(f & r, r);
    EXPECT_EQ(f & c, 0u);
    startup_cleared += (c & kFaultStartup) ? 1 : 0;
  }
  EXPECT_EQ(startup_cleared, 1u);
  EXPECT_EQ(d.at(299, static_cast<std::size_t>(drive)), 1.0);
  EXPECT_WITHIN(d.at(299, static_cast<std::size_t>(v)), 0.5, absolute(1e-12));
  EXPECT_WITHIN(d.at(299, static_cast<std::size_t>(est_v)), 0.5, absolute(0.02));
  EXPECT_GT(std::abs(d.at(299, static_cast<std::size_t>(pwm)) - kPwmStop), 5.0);
}

TEST(FlightLog, FaultNamesFollowTheSupervisorsBits) {
  EXPECT_EQ(fault_names(kFaultNone), "none");
  EXPECT_EQ(fault_names(kFaultEstop), "estop");
  EXPECT_EQ(fault_names(kFaultOverTemperature), "over_temperature");
  EXPECT_EQ(fault_names(kFaultObstacle), "obstacle");
  EXPECT_EQ(fault_names(kFaultWatchdog), "watchdog");
  EXPECT_EQ(fault_names(kFaultOverrun), "overrun");
  EXPECT_EQ(fault_names(kFaultJoystickNotNeutral), "joystick_not_neutral");
  EXPECT_EQ(fault_names(kFaultStartup), "startup");
  EXPECT_EQ(fault_names(kFaultSensor | kFaultEstop), "estop+sensor");
}

TEST(FlightLog, SummaryAndCsvSayWhatTheLogHolds) {
  const fs::path dir = scratch_dir("summary");
  const fs::path p = write_runtime_log(dir / "s.wtlog", 50);
  const LogData d = read_log(p.string());
  const LogSummary s = summarize(d);
  EXPECT_EQ(s.records, 50u);
  EXPECT_EQ(s.lost, 0u);
  EXPECT_TRUE(s.clean_end);
  EXPECT_WITHIN(s.t_last_s - s.t_first_s, 49 * 0.005, absolute(1e-9));
  ASSERT_FALSE(s.events.empty());
  EXPECT_NE(s.events.front().raised & kFaultStartup, 0u);
  std::ostringstream csv;
  write_csv(d, csv);
  std::istringstream in(csv.str());
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header.substr(0, 37), "t_s,cycle,wake_late_us,step_us,deadli");
  EXPECT_EQ(first.substr(0, 8), "0.005,0,");  // shortest round-trip text
  std::size_t rows = 1;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 50u);
}

TEST(FlightLog, ValuesOutsideTheirIntegerRangeSummariseAndExportClamped) {
  // a file may give a known channel any type: a NaN or negative f64 deadline count, a u64 at
  // its maximum (it reads back as 2^64) and event bits past 32 bits (the fuzzer's finding: a
  // cast of an out-of-range double is undefined)
  const fs::path p = scratch_dir("clamped") / "c.wtlog";
  LogWriter w;
  std::string error;
  const std::vector<ChannelSpec> ch = {{"deadline_misses", "-", ChannelType::kF64},
                                       {"faults_raised", "-", ChannelType::kF64},
                                       {"faults_cleared", "-", ChannelType::kF64},
                                       {"cycle", "-", ChannelType::kU64}};
  ASSERT_TRUE(w.open(p.string(), {}, ch, {}, &error)) << error;
  std::vector<std::uint8_t> payload(w.payload_bytes());
  const double rows[2][4] = {{-1.0, 1e30, -5.0, 18446744073709551615.0},
                             {NAN, 1.0, 0.0, 18446744073709551615.0}};
  for (const auto& row : rows) {
    std::uint8_t* q = payload.data();
    for (std::size_t i = 0; i < ch.size(); ++i) {
      put_value(ch[i].type, row[i], q);
      q += type_size(ch[i].type);
    }
    ASSERT_TRUE(w.push(payload.data()));
  }
  w.close();
  const LogData d = read_log(p.string());
  ASSERT_EQ(d.records(), 2u);
  const LogSummary s = summarize(d);
  EXPECT_EQ(s.deadline_misses, 0u);
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.events[0].raised, 0xFFFFFFFFu);
  EXPECT_EQ(s.events[0].cleared, 0u);
  std::ostringstream csv;
  write_csv(d, csv, false);
  EXPECT_EQ(csv.str().substr(0, 40), "-1,1e+30,-5,18446744073709551615\nnan,1,0");
}

TEST(RuntimeConfig, TheLoggingSectionIsReadAndChecked) {
  const RuntimeConfig c = parse_config(
      "logging:\n  path: /var/log/wheeltwin/\n  max_file_mb: 16\n  max_files: 5\n"
      "  ring_records: 1024\n",
      "chair.yaml");
  EXPECT_EQ(c.logging.path, "/var/log/wheeltwin/");
  EXPECT_WITHIN(c.logging.writer.max_file_mb, 16.0, absolute(0.0));
  EXPECT_EQ(c.logging.writer.max_files, 5);
  EXPECT_EQ(c.logging.writer.ring_records, 1024u);
  try {
    parse_config("logging:\n  max_files: 1.5\n", "chair.yaml");
    ADD_FAILURE() << "max_files 1.5 accepted";
  } catch (const input::SetupError& e) {
    EXPECT_STREQ(e.what(), "chair.yaml:2:14: logging.max_files = 1.5: must be an integer");
  }
  EXPECT_THROW(parse_config("logging:\n  ring: 4\n", "chair.yaml"), input::SetupError);
}

}  // namespace
}  // namespace wheeltwin::runtime
