// Videos: frame count, duration and resolution (ffprobe); encoder errors; PNG fallback.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>

#include "render_test_support.hpp"
#include "wheeltwin/render/render_runs.hpp"
#include "wheeltwin/render/synthetic_run.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::render {
namespace {

using test_support::TempDir;
using wheeltwin::testing::absolute;

// a short synthetic run: 1.5 s at 50 Hz
std::filesystem::path short_run(const TempDir& tmp, const std::string& name) {
  SyntheticRunSpec spec;
  spec.duration_s = 1.5;
  std::string error;
  EXPECT_TRUE(write_synthetic_run(tmp.path / name, spec, error)) << error;
  return tmp.path / name;
}

RenderOptions small(double fps) {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.fps = fps;
  return o;
}

TEST(RenderRuns, VideoHasExpectedFramesDurationAndSize) {
  TempDir tmp("video");
  const std::filesystem::path runs[] = {short_run(tmp, "run")};
  const auto out = tmp.path / "out" / "run.mp4";
  const Result r = render_runs(runs, out, small(20.0));
  ASSERT_TRUE(r.ok) << r.error;

  // 1.5 s at 20 fps, first and last time included: 31 frames, 1.55 s
  const auto info = test_support::probe(out);
  ASSERT_FALSE(info.is_discarded());
  const auto& stream = info["streams"][0];
  EXPECT_EQ(stream["codec_name"], "h264");
  EXPECT_EQ(stream["pix_fmt"], "yuv420p");
  EXPECT_EQ(stream["width"], 320);
  EXPECT_EQ(stream["height"], 240);
  EXPECT_EQ(std::stoi(stream["nb_read_frames"].get<std::string>()), 31);
  EXPECT_WITHIN(std::stod(info["format"]["duration"].get<std::string>()), 31 / 20.0,
                absolute(1.0 / 20.0));
}

TEST(RenderRuns, SideBySideVideoOfTwoRuns) {
  TempDir tmp("pair");
  const std::filesystem::path runs[] = {short_run(tmp, "a"), short_run(tmp, "b")};
  RenderOptions o = small(10.0);
  o.width = 640;
  o.labels = {"first", "second"};
  const auto out = tmp.path / "pair.mp4";
  const Result r = render_runs(runs, out, o);
  ASSERT_TRUE(r.ok) << r.error;
  const auto info = test_support::probe(out);
  EXPECT_EQ(info["streams"][0]["width"], 640);
  EXPECT_EQ(std::stoi(info["streams"][0]["nb_read_frames"].get<std::string>()), 16);
}

TEST(RenderRuns, MissingEncoderIsAClearError) {
  TempDir tmp("noenc");
  const std::filesystem::path runs[] = {short_run(tmp, "run")};
  RenderOptions o = small(10.0);
  o.ffmpeg = "/nonexistent/ffmpeg";
  const Result r = render_runs(runs, tmp.path / "x.mp4", o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("not found"), std::string::npos) << r.error;
}

TEST(RenderRuns, MissingEncoderFallsBackToPngFrames) {
  TempDir tmp("fallback");
  const std::filesystem::path runs[] = {short_run(tmp, "run")};
  RenderOptions o = small(10.0);
  o.ffmpeg = "/nonexistent/ffmpeg";
  o.png_fallback = true;
  const Result r = render_runs(runs, tmp.path / "x.mp4", o);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NE(r.note.find("PNG"), std::string::npos);

  // 16 frames of 320x240
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(tmp.path / "x_frames")) {
    int w = 0, h = 0;
    ASSERT_TRUE(test_support::png_size(e.path(), w, h)) << e.path();
    EXPECT_EQ(w, 320);
    EXPECT_EQ(h, 240);
    ++count;
  }
  EXPECT_EQ(count, 16);
}

TEST(RenderRuns, FailingEncoderReportsExitStatusAndStderr) {
  TempDir tmp("failenc");
  const std::filesystem::path runs[] = {short_run(tmp, "run")};
  // an "encoder" that complains and exits 3 without reading its input
  const auto fake = tmp.path / "fake_ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\necho 'encoder exploded' >&2\nexit 3\n";
  ::chmod(fake.c_str(), 0755);
  RenderOptions o = small(10.0);
  o.ffmpeg = fake.string();
  const Result r = render_runs(runs, tmp.path / "x.mp4", o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("exit status 3"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("encoder exploded"), std::string::npos) << r.error;
}

TEST(RenderRuns, BadRunDirectoryIsNamed) {
  TempDir tmp("norun");
  const std::filesystem::path runs[] = {tmp.path / "missing"};
  const Result r = render_runs(runs, tmp.path / "x.mp4", small(10.0));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("missing"), std::string::npos) << r.error;
}

TEST(RenderOptions, ParsesCliWords) {
  int w = 0, h = 0;
  EXPECT_TRUE(parse_size("1280x720", w, h));
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 720);
  EXPECT_FALSE(parse_size("1280x", w, h));
  EXPECT_FALSE(parse_size("1280x720p", w, h));
  CameraMode c{};
  EXPECT_TRUE(parse_camera("chase", c));
  EXPECT_EQ(c, CameraMode::chase);
  EXPECT_FALSE(parse_camera("side", c));
  Quality q{};
  EXPECT_TRUE(parse_quality("pretty", q));
  EXPECT_EQ(q, Quality::pretty);
  Layout l{};
  EXPECT_TRUE(parse_layout("overlay", l));
  EXPECT_EQ(l, Layout::overlay);
}

}  // namespace
}  // namespace wheeltwin::render
