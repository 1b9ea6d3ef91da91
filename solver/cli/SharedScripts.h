#pragma once
// The commands that hand their work to a script shipped in share/splatsph/scripts (render: the
// pvbatch launcher; metrics --plot and compare: the matplotlib plots) find it next to the executable,
// in the build tree as after `make install`, and run it as a child process.
#include <string>
#include <vector>

namespace splat::cli {

/// $<env> when set, else <exe dir>/../share/splatsph/scripts/<name> or <exe dir>/share/...; "" if none.
std::string findSharedScript(const std::string& name, const char* env);

/// Runs argv[0] with argv (no shell) and returns its exit code (128 + signal when killed by one);
/// `what` names the command in the messages. 1 when it cannot be started.
int runProgram(const std::vector<std::string>& argv, const std::string& what);

/// The plots of the runs (RunPlots.h) into `dir` by splat_plots.py under $SPLAT_PYTHON or
/// /usr/bin/python3; prints where they are. Returns the exit code (0 ok, 3 cannot write).
int writeRunPlots(const std::string& inputs_json, const std::string& dir, const std::string& what);

}  // namespace splat::cli
