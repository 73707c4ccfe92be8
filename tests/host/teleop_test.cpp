// Teleoperation: keys to commands, and the deadman that stops the chair when keys stop.
#include "wheeltwin/host/teleop.hpp"

#include <gtest/gtest.h>

#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::host {
namespace {

using testing::absolute;

TEST(KeyDecoder, ArrowsWasdSpaceAndQuitAreKeysOtherBytesAreNot) {
  KeyDecoder d;
  auto seq = [&d](const char* bytes) {
    Key k = Key::kNone;
    for (const char* c = bytes; *c != 0; ++c) k = d.feed(static_cast<unsigned char>(*c));
    return k;
  };
  EXPECT_EQ(seq("\x1b[A"), Key::kForward);
  EXPECT_EQ(seq("\x1b[B"), Key::kBack);
  EXPECT_EQ(seq("\x1b[C"), Key::kRight);
  EXPECT_EQ(seq("\x1b[D"), Key::kLeft);
  EXPECT_EQ(seq("w"), Key::kForward);
  EXPECT_EQ(seq("S"), Key::kBack);
  EXPECT_EQ(seq("a"), Key::kLeft);
  EXPECT_EQ(seq("d"), Key::kRight);
  EXPECT_EQ(seq(" "), Key::kStop);
  EXPECT_EQ(seq("q"), Key::kQuit);
  EXPECT_EQ(seq("\x03"), Key::kQuit);
  EXPECT_EQ(seq("x"), Key::kNone);
  EXPECT_EQ(seq("\x1b[Z"), Key::kNone);
}

TEST(Teleop, AKeyHoldsItsCommandForTheDeadmanThenTheChairIsCommandedToRest) {
  TeleopParams p;
  p.speed_mps = 0.4;
  p.yaw_rate_radps = 0.5;
  p.deadman_s = 0.6;
  Teleop t(p);
  EXPECT_WITHIN(t.command(0.0).v_mps, 0.0, absolute(0.0));
  t.press(Key::kForward, 1.0);
  EXPECT_WITHIN(t.command(1.0).v_mps, 0.4, absolute(0.0));
  EXPECT_WITHIN(t.command(1.59).v_mps, 0.4, absolute(0.0));
  EXPECT_WITHIN(t.command(1.61).v_mps, 0.0, absolute(0.0));
  // a repeated key (a held key on a terminal) keeps it going
  t.press(Key::kForward, 1.5);
  EXPECT_WITHIN(t.command(2.05).v_mps, 0.4, absolute(0.0));
  t.press(Key::kLeft, 2.1);
  EXPECT_WITHIN(t.command(2.1).v_mps, 0.0, absolute(0.0));
  EXPECT_WITHIN(t.command(2.1).w_radps, 0.5, absolute(0.0));
  t.press(Key::kBack, 2.2);
  EXPECT_WITHIN(t.command(2.2).v_mps, -0.2, absolute(0.0));
  t.press(Key::kStop, 2.3);
  EXPECT_WITHIN(t.command(2.3).v_mps, 0.0, absolute(0.0));
  EXPECT_FALSE(t.quit());
  t.press(Key::kFaster, 2.4);
  t.press(Key::kRight, 2.4);
  EXPECT_WITHIN(t.command(2.4).w_radps, -0.5 * 1.25, absolute(1e-15));
  t.press(Key::kQuit, 2.5);
  EXPECT_TRUE(t.quit());
  EXPECT_WITHIN(t.command(2.5).w_radps, 0.0, absolute(0.0));
}

}  // namespace
}  // namespace wheeltwin::host
