#include "wheeltwin/render/render_profile.hpp"

#include <time.h>

namespace wheeltwin::render {

namespace {

double seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

StageTimer::StageTimer(RenderProfile* profile, RenderStage stage) noexcept
    : profile_(profile), stage_(static_cast<int>(stage)) {
  if (profile_ == nullptr) return;
  cpu0_ = seconds(CLOCK_PROCESS_CPUTIME_ID);
  wall0_ = seconds(CLOCK_MONOTONIC);
}

void StageTimer::stop() noexcept {
  if (profile_ == nullptr) return;
  profile_->cpu_s[stage_] += seconds(CLOCK_PROCESS_CPUTIME_ID) - cpu0_;
  profile_->wall_s[stage_] += seconds(CLOCK_MONOTONIC) - wall0_;
  profile_ = nullptr;
}

}  // namespace wheeltwin::render
