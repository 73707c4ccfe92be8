// The host's reference frames: the horizon burst, then two samples a period, each sample in
// two consecutive frames, and the final flag on the trajectory's last instant.
#include "wheeltwin/host/reference_stream.hpp"

#include <gtest/gtest.h>

#include "wheeltwin/control/trajectory/reference_trajectory.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::host {
namespace {

using testing::absolute;

// x = v t along x at 0.3 m/s
class Line final : public control::ReferenceTrajectory {
 public:
  control::Reference at(double t_s) const noexcept override {
    control::Reference r;
    r.pose = {0.3 * t_s, 0.0, 0.0};
    r.eta = {0.3, 0.0};
    return r;
  }
  double duration_s() const noexcept override { return 1.0; }
};

TEST(ReferenceStream, BurstsTheHorizonThenSendsEachSampleTwiceAndEndsWithTheFinalFlag) {
  Line line;
  ReferenceStream s;
  s.configure(&line, Eigen::Vector3d(1.0, 2.0, 0.5), 0.005, 1.0);
  s.restart();
  // the first period: samples 0 .. lead + 1 (51 samples of 5 ms) in frames of two
  auto f = s.frames(0.0);
  ASSERT_EQ(f.size(), 26u);
  EXPECT_EQ(f.front().trajectory_id, 1u);
  EXPECT_WITHIN(f.front().anchor[1], 2.0, absolute(0.0));
  EXPECT_WITHIN(f.back().samples[f.back().count - 1].t_s, 0.255, absolute(1e-12));
  s.sent();
  // then the samples at t + 0.25 and t + 0.255: the first of them was the previous period's second
  f = s.frames(0.005);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].count, 2u);
  EXPECT_WITHIN(f[0].samples[0].t_s, 0.255, absolute(1e-12));
  EXPECT_WITHIN(f[0].samples[1].x_m, 0.3 * 0.26, absolute(1e-12));
  EXPECT_EQ(f[0].flags, 0u);
  EXPECT_FALSE(s.final_sent());
  // near the end: the last sample is at the end instant, flagged, and nothing after it
  f = s.frames(0.752);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].count, 1u);
  EXPECT_WITHIN(f[0].samples[0].t_s, 1.0, absolute(0.0));
  EXPECT_EQ(f[0].flags, runtime::ReferencePayload::kFlagFinal);
  EXPECT_TRUE(s.final_sent());
  // a new trajectory: a new id and the horizon again
  s.restart();
  f = s.frames(0.0);
  EXPECT_EQ(f.front().trajectory_id, 2u);
  EXPECT_EQ(f.size(), 26u);
}

}  // namespace
}  // namespace wheeltwin::host
