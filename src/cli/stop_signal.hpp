// SIGINT and SIGTERM as a request to stop: the first sets a flag the runs poll (they end, write
// what they computed and say so); a second one ends the process at once.
#pragma once

#include <atomic>

namespace wheeltwin::cli {

/// Installs the SIGINT and SIGTERM handlers (once) and returns the flag they set.
const std::atomic<bool>& catch_stop_signals();

}  // namespace wheeltwin::cli
