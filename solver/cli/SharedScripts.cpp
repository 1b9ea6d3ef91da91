#include "SharedScripts.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "common/AtomicFile.h"
#include "common/Error.h"

namespace splat::cli {

namespace fs = std::filesystem;

std::string findSharedScript(const std::string& name, const char* env) {
  if (const char* e = env ? std::getenv(env) : nullptr; e && *e) return e;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  for (const fs::path& share : {exe.parent_path().parent_path() / "share", exe.parent_path() / "share"}) {
    const fs::path p = share / "splatsph" / "scripts" / name;
    if (fs::exists(p, ec)) return p.string();
  }
  return {};
}

int runProgram(const std::vector<std::string>& args, const std::string& what) {
  std::vector<std::string> all = args;
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout.flush();
  const pid_t pid = fork();
  if (pid < 0) {
    std::cerr << "error: " << what << ": cannot start " << args[0] << ": " << std::strerror(errno) << "\n";
    return kInternal;
  }
  if (pid == 0) {
    execv(argv[0], argv.data());
    std::cerr << "error: " << what << ": cannot run " << args[0] << ": " << std::strerror(errno) << "\n";
    _exit(kInternal);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return kInternal;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : kInterrupted;
}

int writeRunPlots(const std::string& inputs_json, const std::string& dir, const std::string& what) {
  const std::string script = findSharedScript("splat_plots.py", "SPLAT_PLOTS");
  if (script.empty()) {
    std::cerr << "error: " << what
              << ": share/splatsph/scripts/splat_plots.py was not found next to this "
                 "executable (build with the plugin: -DSPLAT_BUILD_PLUGIN=ON) and $SPLAT_PLOTS is not set\n";
    return kInternal;
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    std::cerr << "error: " << what << ": cannot create the plot folder " << dir << ": " << ec.message()
              << "\n";
    return kOutput;
  }
  const fs::path inputs = fs::path(dir) / "plot_inputs.json";
  try {
    writeFileAtomically(inputs.string(), inputs_json);
  } catch (const std::exception& e) {
    std::cerr << "error: " << what << ": " << e.what() << "\n";
    return kOutput;
  }
  const char* py = std::getenv("SPLAT_PYTHON");
  return runProgram({py && *py ? py : "/usr/bin/python3", script, inputs.string()}, what);
}

}  // namespace splat::cli
