// splatsph: the SplatSPH command line. Subcommands live in their own files (Commands.h).
#include <iostream>

#include "Commands.h"
#include "RunFolder.h"
#include "common/Error.h"

int main(int argc, char** argv) {
  using namespace splat;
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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? cli::kOk : cli::kBadInput;
  } catch (const CaseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return cli::kBadInput;
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return cli::kOutput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return cli::kInternal;
  }
  return exit_code;
}
