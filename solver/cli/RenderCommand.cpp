// splatsph render RUN.pvd -o DIR [...]: offscreen PNG batches, montage and movie of a run.
// The rendering itself is the pvbatch script pvplugin/scripts/splat_render.py; this command finds
// its launcher (share/splatsph/scripts/splat-render next to the executable, in the build tree as
// after `make install`, or $SPLAT_RENDER) and hands it every argument. The launcher finds pvbatch
// and starts Xvfb when there is no display; its exit code is ours (docs/paraview.md).
#include <iostream>
#include <string>
#include <vector>

#include "Commands.h"
#include "SharedScripts.h"

namespace splat::cli {

void addRenderCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "render",
      "offscreen PNG images of a run: RUN.pvd -o DIR [--views oblique,side,top,section] "
      "[--color phase|temperature] [--every N] [--size WxH] [--montage-times T1,T2,..|auto|none] "
      "[--no-movie]; pvbatch under xvfb-run (`splatsph render --help` for all options)");
  // Every argument, --help included, belongs to the pvbatch script.
  cmd->prefix_command();
  cmd->set_help_flag();
  cmd->allow_extras();
  cmd->callback([cmd, &exit_code] {
    const std::string launcher = findSharedScript("splat-render", "SPLAT_RENDER");
    if (launcher.empty()) {
      std::cerr << "error: render: the launcher share/splatsph/scripts/splat-render was not found next to "
                   "this executable (build with the plugin: -DSPLAT_BUILD_PLUGIN=ON) and $SPLAT_RENDER is "
                   "not set\n";
      exit_code = kInternal;
      return;
    }
    std::vector<std::string> argv{launcher};
    for (const std::string& a : cmd->remaining()) argv.push_back(a);
    exit_code = runProgram(argv, "render");
  });
}

}  // namespace splat::cli
