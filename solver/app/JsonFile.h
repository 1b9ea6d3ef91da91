#pragma once
// A run folder's JSON records (run.json, metrics_summary.json) read as they may be: absent, or cut short
// by a kill while being written.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace splat {

/// The file's JSON; null when it is missing or does not parse (cut short by a kill: as if absent).
inline nlohmann::json readJsonFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

}  // namespace splat
