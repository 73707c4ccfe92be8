#include "stop_signal.hpp"

#include <csignal>

namespace wheeltwin::cli {
namespace {

std::atomic<bool> g_stop{false};

// first SIGINT/SIGTERM: stop; second: the default action
extern "C" void on_stop_signal(int sig) {
  if (g_stop.exchange(true)) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

}  // namespace

const std::atomic<bool>& catch_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  return g_stop;
}

}  // namespace wheeltwin::cli
