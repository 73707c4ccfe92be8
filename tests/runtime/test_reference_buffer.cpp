// The runtime's horizon buffer of a reference trajectory, and trajectory mode in the
// ChairController: what the law gets from the host's samples.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "wheeltwin/runtime/host_inputs.hpp"
#include "wheeltwin/runtime/reference_buffer.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::runtime {
namespace {

using wheeltwin::testing::absolute;

// a frame of trajectory id with samples at t0 and t0 + 0.005 of a straight line at v along x
ReferencePayload frame(std::uint32_t id, double host_t_s, double t0, double v = 0.5) {
  ReferencePayload p;
  p.trajectory_id = id;
  p.host_t_s = host_t_s;
  p.count = 2;
  for (int i = 0; i < 2; ++i) {
    const double t = t0 + 0.005 * i;
    p.samples[i] = {t, v * t, 0.0, 0.0, v, 0.0, 0.0, 0.0};
  }
  return p;
}

TEST(ReferenceBuffer, InterpolatesBetweenSamplesOnTheHostsClock) {
  ReferenceBuffer b;
  // sent at host time 0, arriving at runtime time 10: trajectory time = runtime time - 10
  ASSERT_TRUE(b.accept(frame(1, 0.0, 0.0), 10.0));
  ASSERT_TRUE(b.accept(frame(1, 0.0, 0.01), 10.0));
  control::Reference r;
  ASSERT_EQ(b.at(10.0075, &r), ReferenceLookup::kOk);
  EXPECT_WITHIN(r.pose.x(), 0.5 * 0.0075, absolute(1e-12));
  EXPECT_WITHIN(r.eta.x(), 0.5, absolute(1e-12));
  EXPECT_WITHIN(b.lead_s(10.0075), 0.0075, absolute(1e-12));
  // a faster frame lowers the offset: the same runtime time is later on the trajectory
  ASSERT_TRUE(b.accept(frame(1, 0.005, 0.02), 10.0025));
  ASSERT_EQ(b.at(10.0075, &r), ReferenceLookup::kOk);
  EXPECT_WITHIN(r.pose.x(), 0.5 * 0.01, absolute(1e-12));
}

TEST(ReferenceBuffer, SamplesAreKeptOnceInTimeOrder) {
  ReferenceBuffer b;
  ASSERT_TRUE(b.accept(frame(1, 0.0, 0.0), 0.0));
  ASSERT_TRUE(b.accept(frame(1, 0.0, 0.005), 0.0));  // 0.005 again, then 0.01
  EXPECT_EQ(b.size(), 3u);
  ASSERT_TRUE(b.accept(frame(1, 0.0, 0.0), 0.0));  // old: skipped
  EXPECT_EQ(b.size(), 3u);
}

TEST(ReferenceBuffer, RunsDryPastTheNewestSampleAndHoldsAfterTheFinalOne) {
  ReferenceBuffer b;
  ASSERT_TRUE(b.accept(frame(1, 0.0, 0.0), 0.0));
  control::Reference r;
  EXPECT_EQ(b.at(0.006, &r), ReferenceLookup::kDry);
  ReferencePayload last = frame(1, 0.0, 0.005);
  last.flags = ReferencePayload::kFlagFinal;
  ASSERT_TRUE(b.accept(last, 0.0));
  EXPECT_TRUE(b.ended());
  ASSERT_EQ(b.at(1.0, &r), ReferenceLookup::kHold);
  EXPECT_WITHIN(r.pose.x(), 0.5 * 0.01, absolute(1e-12));
  EXPECT_WITHIN(r.eta.x(), 0.0, absolute(0.0));
}

TEST(ReferenceBuffer, ANewTrajectoryEmptiesTheBufferAndBadFramesAreRefused) {
  ReferenceBuffer b;
  ASSERT_TRUE(b.accept(frame(1, 0.0, 0.0), 0.0));
  ASSERT_TRUE(b.accept(frame(2, 5.0, 5.0), 0.0));
  EXPECT_EQ(b.trajectory_id(), 2u);
  EXPECT_EQ(b.size(), 2u);
  EXPECT_FALSE(b.accept(frame(0, 0.0, 6.0), 0.0));  // id 0
  ReferencePayload nan = frame(2, 0.0, 6.0);
  nan.samples[1].y_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(b.accept(nan, 0.0));
  EXPECT_EQ(b.size(), 2u);
  EXPECT_EQ(b.rejected(), 2u);
}

TEST(HostInputs, TheNewestKindOfFrameIsTheModeInForce) {
  HostInputs h;
  EXPECT_EQ(h.reference(), nullptr);
  h.on_reference(frame(1, 0.0, 0.0), 0.0);
  ASSERT_NE(h.reference(), nullptr);
  h.on_command(0.2, 0.0, 0.01);
  EXPECT_EQ(h.reference(), nullptr);
  ASSERT_NE(h.command(), nullptr);
  EXPECT_EQ(h.command()->id, 1u);
  h.on_reference(frame(1, 0.01, 0.01), 0.01);
  EXPECT_NE(h.reference(), nullptr);
}

}  // namespace
}  // namespace wheeltwin::runtime
