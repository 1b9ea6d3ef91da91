// splatsph: the SplatSPH command line. Subcommands live in their own files (Commands.h).
#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "Commands.h"
#include "OpenMpWaiting.h"
#include "RunFolder.h"
#include "common/Error.h"

namespace splat::cli {
namespace {
std::vector<std::string> g_command_line;
}
void setCommandLine(int argc, char** argv) { g_command_line.assign(argv, argv + argc); }
const std::vector<std::string>& commandLine() { return g_command_line; }
}  // namespace splat::cli

int main(int argc, char** argv) {
  using namespace splat;
  // OpenMP threads that spin at each of a step's ~14 barriers burn a core that another process (or a
  // descheduled partner thread) needs: 8x to 50x slower on a loaded 2-core machine. Threads that sleep
  // at once pay a wake-up at every barrier: the 2D reference case gains nothing from a second thread.
  // A short spin first (OpenMpWaiting.h). libgomp reads these when it loads, before main, so unless the
  // user chose a policy the solver re-executes itself with OMP_WAIT_POLICY=PASSIVE and, unless set,
  // GOMP_SPINCOUNT=300 (run.json records both).
  if (!std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", kDefaultWaitPolicy, 1);
    if (!std::getenv("GOMP_SPINCOUNT")) setenv("GOMP_SPINCOUNT", kDefaultSpinCount, 1);
    execv("/proc/self/exe", argv);  // returns only on failure: go on with the default policy
  }
  CLI::App app{"SplatSPH: SPH simulation of molten droplet impact, spreading and solidification"};
  app.require_subcommand(1);
  app.set_version_flag("--version", versionString());
  int exit_code = cli::kOk;
  cli::addRunCommand(app, exit_code);
  cli::addCheckCommand(app, exit_code);
  cli::addCaseFormatCommand(app, exit_code);
  cli::addMetricsCommand(app, exit_code);
  cli::addRenderCommand(app, exit_code);
  cli::addBenchCommand(app, exit_code);
  cli::addCalibrateCommand(app, exit_code);
  cli::addSweepCommand(app, exit_code);
  cli::addCompareCommand(app, exit_code);
  cli::addStudyCommand(app, exit_code);
  cli::setCommandLine(argc, argv);
  // A first word that is neither an option nor a subcommand is a mistyped subcommand: say so (CLI11
  // would say "A subcommand is required", and with --help print the main help and exit 0).
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "error: unknown subcommand '" << argv[1] << "'; one of: " << names
                << " (splatsph --help)\n";
      return cli::kBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? cli::kOk : cli::kBadInput;
  } catch (const CaseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return cli::kBadInput;
  } catch (const InstabilityError& e) {  // calibrate's drops (run reports its own, with the frames kept)
    std::cerr << "error: " << e.what() << "\n";
    return cli::kUnstable;
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return cli::kOutput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return cli::kInternal;
  }
  return exit_code;
}
