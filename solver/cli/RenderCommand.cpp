// splatsph render RUN.pvd -o DIR [...]: offscreen PNG batches, montage and movie of a run.
// The rendering itself is the pvbatch script pvplugin/scripts/splat_render.py; this command finds
// its launcher (share/splatsph/scripts/splat-render next to the executable, in the build tree as
// after `make install`, or $SPLAT_RENDER) and hands it every argument. The launcher finds pvbatch
// and starts Xvfb when there is no display; its exit code is ours (docs/paraview.md).
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "Commands.h"

namespace splat::cli {
namespace {

namespace fs = std::filesystem;

/// The launcher: $SPLAT_RENDER, else <exe dir>/../share/splatsph/scripts/splat-render.
std::string findLauncher() {
  if (const char* env = std::getenv("SPLAT_RENDER"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  for (const fs::path& share : {exe.parent_path().parent_path() / "share", exe.parent_path() / "share"}) {
    const fs::path p = share / "splatsph" / "scripts" / "splat-render";
    if (fs::exists(p, ec)) return p.string();
  }
  return {};
}

int runLauncher(const std::string& launcher, const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::vector<std::string> all{launcher};
  all.insert(all.end(), args.begin(), args.end());
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout.flush();
  const pid_t pid = fork();
  if (pid < 0) {
    std::cerr << "error: render: cannot start " << launcher << ": " << std::strerror(errno) << "\n";
    return kInternal;
  }
  if (pid == 0) {
    execv(launcher.c_str(), argv.data());
    std::cerr << "error: render: cannot run " << launcher << ": " << std::strerror(errno) << "\n";
    _exit(kInternal);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return kInternal;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return kInterrupted;
}

}  // namespace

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
    const std::string launcher = findLauncher();
    if (launcher.empty()) {
      std::cerr << "error: render: the launcher share/splatsph/scripts/splat-render was not found next to "
                   "this executable (build with the plugin: -DSPLAT_BUILD_PLUGIN=ON) and $SPLAT_RENDER is "
                   "not set\n";
      exit_code = kInternal;
      return;
    }
    exit_code = runLauncher(launcher, cmd->remaining());
  });
}

}  // namespace splat::cli
