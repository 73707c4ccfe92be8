#include "wheeltwin/deploy/runtime_log_merge.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "wheeltwin/runtime/log_format.hpp"
#include "wheeltwin/runtime/log_reader.hpp"

namespace wheeltwin::deploy {

namespace fs = std::filesystem;
namespace fl = runtime::flightlog;

namespace {

// how far ahead of the last match a runtime record is looked for [records]
constexpr std::size_t kMatchWindow = 50;

const char* const kMerged[] = {"est_x_m",
                               "est_y_m",
                               "est_th_rad",
                               "est_v_mps",
                               "est_w_radps",
                               "est_wheel_speed_r_radps",
                               "est_wheel_speed_l_radps",
                               "est_slip",
                               "est_bristle_r_m",
                               "est_bristle_l_m",
                               "est_normal_load_r_N",
                               "est_normal_load_l_N",
                               "est_theta_r",
                               "est_theta_l",
                               "law_torque_r_Nm",
                               "law_torque_l_Nm",
                               "torque_r_Nm",
                               "torque_l_Nm",
                               "ctrl_status",
                               "safety_present",
                               "mode_automatic",
                               "force_stop",
                               "faults",
                               "setpoint_v_mps",
                               "setpoint_w_radps",
                               "sensor_checks",
                               "sensor_latched",
                               "over_temperature_latched",
                               nullptr};

const char* const kHost[] = {"cmd_present", "cmd_id",      "cmd_received_t_s", "cmd_v_mps",
                             "cmd_w_radps", "ref_x_m",     "ref_y_m",          "ref_th_rad",
                             "ref_v_mps",   "ref_w_radps", "ref_v_dot_mps2",   "ref_w_dot_radps2",
                             nullptr};

void put_u64(std::uint8_t* p, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

}  // namespace

const char* const* merged_channels() noexcept {
  return kMerged;
}

const char* const* host_channels() noexcept {
  return kHost;
}

MergeReport merge_runtime_log(const fs::path& twin_log, const fs::path& runtime_log,
                              bool with_host) {
  fl::LogData twin = fl::read_log(twin_log.string());
  const fl::LogData rt = fl::read_log(runtime_log.string());
  MergeReport rep;
  rep.twin_periods = twin.records();
  rep.runtime_records = rt.records();

  // the channel pairs (twin column, runtime column) merged, and the matching keys
  std::vector<std::pair<int, int>> cols;
  for (const char* const* n = kMerged; *n != nullptr; ++n) {
    const int a = twin.channel(*n), b = rt.channel(*n);
    if (a >= 0 && b >= 0) cols.emplace_back(a, b);
  }
  // an external host's message as the runtime followed it: the command speeds are the
  // reference speeds its law tracked (the trajectory's in trajectory mode, the limited
  // setpoint in velocity mode), so that a closed-loop replay drives what the chair followed
  std::vector<std::pair<int, int>> host_cols;
  for (const char* const* n = kHost; with_host && *n != nullptr; ++n) {
    const std::string name = *n;
    const std::string from = name == "cmd_v_mps"     ? "ref_v_mps"
                             : name == "cmd_w_radps" ? "ref_w_radps"
                                                     : name;
    const int a = twin.channel(name), b = rt.channel(from);
    if (a >= 0 && b >= 0) host_cols.emplace_back(a, b);
  }
  const int ta = twin.channel("enc_angle_r_rad"), tb = twin.channel("enc_angle_l_rad");
  const int ra = rt.channel("enc_angle_r_rad"), rb = rt.channel("enc_angle_l_rad");
  const int rok = rt.channel("sample_ok");
  if (ta < 0 || tb < 0 || ra < 0 || rb < 0 || rok < 0)
    throw std::runtime_error(twin_log.string() +
                             ": no encoder angles to match the runtime's log by");

  // in order: the runtime record that read the twin's sample of this period
  const std::size_t nc = twin.channels.size();
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> match(twin.records(), kNone);
  auto same = [&](std::size_t k, std::size_t i) {
    return rt.at(i, rok) != 0.0 && rt.at(i, ra) == twin.at(k, ta) && rt.at(i, rb) == twin.at(k, tb);
  };
  std::size_t j = 0;
  for (std::size_t k = 0; k < twin.records(); ++k) {
    for (std::size_t i = j; i < std::min(rt.records(), j + kMatchWindow); ++i) {
      if (same(k, i)) {
        match[k] = i;
        j = i + 1;
        break;
      }
    }
  }
  // at rest the angles repeat, and the first runtime record that shows them need not be the
  // one that read the sample: a period takes the runtime record before the next period's
  // when that one shows its angles (moving, the angles are unique and nothing changes; at
  // rest before a start, the periods line up with the first moving one, which is unambiguous)
  for (std::size_t k = twin.records(); k-- > 1;) {
    const std::size_t next = match[k];
    if (next == kNone || next == 0 || !same(k - 1, next - 1)) continue;
    match[k - 1] = next - 1;
  }
  std::size_t last = 0;  // the runtime record of the last matched period
  for (std::size_t k = 0; k < twin.records(); ++k) {
    if (match[k] != kNone) {
      for (const auto& [tc, rc] : cols) twin.values[k * nc + tc] = rt.at(match[k], rc);
      ++rep.matched;
      last = match[k];
    }
    // the host's channels: an unmatched period holds the last matched period's
    for (const auto& [tc, rc] : host_cols) {
      if (rt.records() > 0) twin.values[k * nc + tc] = rt.at(last, rc);
    }
  }

  // the same header, the merged records, an end record
  std::vector<std::uint8_t> bytes = fl::encode_header(twin.meta, twin.channels);
  const std::size_t pb = fl::payload_bytes(twin.channels);
  std::vector<std::uint8_t> payload(pb), frame(fl::kRecordOverhead + std::max<std::size_t>(pb, 16));
  for (std::size_t k = 0; k < twin.records(); ++k) {
    std::size_t off = 0;
    for (std::size_t c = 0; c < nc; ++c) {
      fl::put_value(twin.channels[c].type, twin.at(k, c), payload.data() + off);
      off += fl::type_size(twin.channels[c].type);
    }
    fl::frame_record(fl::RecordKind::kData, twin.seq[k], payload.data(), pb, frame.data());
    bytes.insert(bytes.end(), frame.begin(), frame.begin() + fl::kRecordOverhead + pb);
  }
  std::uint8_t end[16];
  put_u64(end, twin.records());
  put_u64(end + 8, twin.lost_reported);
  fl::frame_record(fl::RecordKind::kEnd, twin.seq.empty() ? 0 : twin.seq.back(), end, 16,
                   frame.data());
  bytes.insert(bytes.end(), frame.begin(), frame.begin() + fl::kRecordOverhead + 16);
  const fs::path tmp = twin_log.string() + ".merge";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
    if (!f) throw std::runtime_error(tmp.string() + ": cannot write the merged log");
  }
  fs::rename(tmp, twin_log);
  return rep;
}

}  // namespace wheeltwin::deploy
