// The runtime's log of a HIL run merged into the twin's: records matched by the sample they
// read, in order, whatever the runtime's extra or missing periods.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>
#include <vector>

#include "wheeltwin/deploy/runtime_log_merge.hpp"
#include "wheeltwin/runtime/log_format.hpp"
#include "wheeltwin/runtime/log_reader.hpp"
#include "wheeltwin/runtime/log_writer.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace fs = std::filesystem;
namespace fl = wheeltwin::runtime::flightlog;
namespace wt = wheeltwin::testing;

namespace {

// writes rows (one value per channel, all f64) as a closed log
void write_log(const fs::path& path, const std::vector<std::string>& names,
               const std::vector<std::vector<double>>& rows) {
  std::vector<fl::ChannelSpec> channels;
  for (const std::string& n : names) channels.push_back({n, "-", fl::ChannelType::kF64});
  fl::LogWriter w;
  std::string error;
  ASSERT_TRUE(w.open(path.string(), {{"source", "test"}}, channels, {}, &error)) << error;
  std::vector<std::uint8_t> payload(fl::payload_bytes(channels));
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c)
      fl::put_value(fl::ChannelType::kF64, row[c], payload.data() + 8 * c);
    // the ring drains every few milliseconds: wait instead of dropping
    while (!w.push(payload.data())) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  w.close();
}

}  // namespace

TEST(RuntimeLogMerge, RuntimeEstimateLandsOnThePeriodWhoseSampleItRead) {
  const fs::path dir = fs::temp_directory_path() / "wheeltwin_merge_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // the twin: 40 periods, encoder angles 0.01 k, no estimate
  std::vector<std::vector<double>> twin;
  for (int k = 0; k < 40; ++k) twin.push_back({0.01 * k, -0.02 * k, NAN, 7.0});
  write_log(dir / "twin.wtlog", {"enc_angle_r_rad", "enc_angle_l_rad", "est_x_m", "t_s"}, twin);
  // the runtime: two periods before the first sample, then each sample once, period 20's
  // sample lost on the link; its estimate is 100 + the sample's index
  std::vector<std::vector<double>> rt = {{0.0, 0.0, 0.0, -1.0}, {0.0, 0.0, 0.0, -1.0}};
  for (int k = 0; k < 40; ++k) {
    if (k == 20) continue;
    rt.push_back({1.0, 0.01 * k, -0.02 * k, 100.0 + k});
  }
  write_log(dir / "rt.wtlog", {"sample_ok", "enc_angle_r_rad", "enc_angle_l_rad", "est_x_m"}, rt);

  const wheeltwin::deploy::MergeReport m =
      wheeltwin::deploy::merge_runtime_log(dir / "twin.wtlog", dir / "rt.wtlog");
  EXPECT_EQ(m.twin_periods, 40u);
  EXPECT_EQ(m.matched, 39u);
  EXPECT_EQ(m.runtime_records, 41u);

  const fl::LogData d = fl::read_log((dir / "twin.wtlog").string());
  ASSERT_EQ(d.records(), 40u);
  EXPECT_TRUE(d.clean_end);
  EXPECT_EQ(d.meta_value("source"), "test");
  const int est = d.channel("est_x_m"), t = d.channel("t_s");
  for (std::size_t k = 0; k < 40; ++k) {
    if (k == 20) {
      EXPECT_TRUE(std::isnan(d.at(k, est))) << "the lost sample's period keeps the twin's NaN";
    } else {
      EXPECT_WITHIN(d.at(k, est), 100.0 + static_cast<double>(k), wt::absolute(0.0)) << k;
    }
    EXPECT_WITHIN(d.at(k, t), 7.0, wt::absolute(0.0)) << "the twin's own channels stay";
  }
  fs::remove_all(dir);
}

TEST(RuntimeLogMerge, PeriodsAtRestLineUpWithTheFirstMovingPeriod) {
  const fs::path dir = fs::temp_directory_path() / "wheeltwin_merge_rest_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // the twin: 10 periods at rest (angles 0), then moving
  std::vector<std::vector<double>> twin;
  for (int k = 0; k < 30; ++k) {
    const double a = k < 10 ? 0.0 : 0.01 * (k - 9);
    twin.push_back({a, -a, NAN});
  }
  write_log(dir / "twin.wtlog", {"enc_angle_r_rad", "enc_angle_l_rad", "est_x_m"}, twin);
  // the runtime: 4 periods at rest before the twin's first logged period (the same angles),
  // then each of the twin's samples once; its estimate is 100 + the twin period it read
  std::vector<std::vector<double>> rt;
  for (int k = 0; k < 4; ++k) rt.push_back({1.0, 0.0, 0.0, -1.0});
  for (int k = 0; k < 30; ++k) rt.push_back({1.0, twin[k][0], twin[k][1], 100.0 + k});
  write_log(dir / "rt.wtlog", {"sample_ok", "enc_angle_r_rad", "enc_angle_l_rad", "est_x_m"}, rt);

  const wheeltwin::deploy::MergeReport m =
      wheeltwin::deploy::merge_runtime_log(dir / "twin.wtlog", dir / "rt.wtlog");
  EXPECT_EQ(m.matched, 30u);
  const fl::LogData d = fl::read_log((dir / "twin.wtlog").string());
  ASSERT_EQ(d.records(), 30u);
  const int est = d.channel("est_x_m");
  for (std::size_t k = 0; k < 30; ++k)
    EXPECT_WITHIN(d.at(k, est), 100.0 + static_cast<double>(k), wt::absolute(0.0)) << k;
  fs::remove_all(dir);
}
