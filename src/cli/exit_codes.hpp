// Exit codes of every `wheeltwin` command (documented in docs/cli.md).
#pragma once

namespace wheeltwin::cli {

inline constexpr int kExitOk = 0;            ///< Everything ran and every run is ok.
inline constexpr int kExitRunFailed = 1;     ///< A run diverged or failed; outputs still written.
inline constexpr int kExitInvalidInput = 2;  ///< Bad command line or invalid input file.
inline constexpr int kExitInternal = 3;      ///< I/O or internal error.
inline constexpr int kExitIncomplete = 4;    ///< run or batch interrupted, or merge found gaps.

}  // namespace wheeltwin::cli
