#pragma once
// What the end-to-end tests share: the splatsph under test, the source tree, reading a file whole.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace splat::e2e {

inline const std::string kExe = SPLATSPH_EXE;
inline const std::string kSource = SPLAT_SOURCE_DIR;

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace splat::e2e
