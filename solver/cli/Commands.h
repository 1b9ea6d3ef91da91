#pragma once
// Each `splatsph` subcommand registers itself on the CLI11 app; its callback stores the exit code.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace splat::cli {

/// Exit codes: 0 ok, 1 internal error, 2 bad input (case, arguments), 3 output error,
/// 4 the run went unstable, 128 + signal when interrupted (130 Ctrl-C/SIGINT, 143 SIGTERM, 129 SIGHUP).
enum ExitCode { kOk = 0, kInternal = 1, kBadInput = 2, kOutput = 3, kUnstable = 4, kInterrupted = 130 };

/// The command line as given (argv), for run.json.
void setCommandLine(int argc, char** argv);
const std::vector<std::string>& commandLine();

void addRunCommand(CLI::App& app, int& exit_code);
void addCheckCommand(CLI::App& app, int& exit_code);
void addCaseFormatCommand(CLI::App& app, int& exit_code);
void addMetricsCommand(CLI::App& app, int& exit_code);    // MetricsCommand.cpp (filters)
void addRenderCommand(CLI::App& app, int& exit_code);     // RenderCommand.cpp (pvbatch launcher)
void addBenchCommand(CLI::App& app, int& exit_code);      // BenchCommand.cpp (core benchmark)
void addCalibrateCommand(CLI::App& app, int& exit_code);  // CalibrateCommand.cpp (surface tension)
void addSweepCommand(CLI::App& app, int& exit_code);      // SweepCommand.cpp (a grid of runs)
void addCompareCommand(CLI::App& app, int& exit_code);    // CompareCommand.cpp (runs' plots overlaid)
void addStudyCommand(CLI::App& app, int& exit_code);      // StudyCommand.cpp (accuracy against cost)

}  // namespace splat::cli
