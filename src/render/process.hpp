// Running a helper program (gnuplot) to completion with its output captured.
#pragma once

#include <string>
#include <vector>

namespace wheeltwin::render {

/// Runs `args` (args[0] an executable path) with stdin closed, in the folder `cwd` (empty:
/// this process's), waits, and returns true when it exits with status 0. Otherwise `error`
/// holds the exit status and the last lines the program printed.
bool run_program(const std::vector<std::string>& args, std::string& error,
                 const std::string& cwd = {});

}  // namespace wheeltwin::render
