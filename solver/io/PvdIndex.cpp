#include "PvdIndex.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/AtomicFile.h"
#include "common/Error.h"

namespace splat {

void PvdIndex::add(double time, const std::string& relative_file) {
  entries_.push_back({time, relative_file});
  try {
    write();
  } catch (...) {
    entries_.pop_back();  // the index on disk does not name it either
    throw;
  }
}

void PvdIndex::resume(std::size_t keep) {
  // Before its first frame a run may have no index yet.
  std::vector<Entry> e = keep == 0 && !std::filesystem::exists(path_) ? std::vector<Entry>{} : read(path_);
  if (e.size() < keep)
    throw OutputError(path_ + " lists " + std::to_string(e.size()) + " frames, fewer than the " +
                      std::to_string(keep) + " its checkpoint was written after");
  e.resize(keep);
  entries_ = std::move(e);
  write();
}

void PvdIndex::write() const {
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
       "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
       "  <Collection>\n";
  char buf[64];
  for (const auto& e : entries_) {
    // %.17g round-trips a double exactly.
    std::snprintf(buf, sizeof buf, "%.17g", e.time);
    o << "    <DataSet timestep=\"" << buf << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
  }
  o << "  </Collection>\n</VTKFile>\n";
  writeFileAtomically(path_, o.str());
}

std::vector<PvdIndex::Entry> PvdIndex::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw OutputError("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.find("<VTKFile type=\"Collection\"") == std::string::npos ||
      text.find("</VTKFile>") == std::string::npos)
    throw OutputError(path + " is not a complete .pvd collection");
  std::vector<Entry> out;
  static const std::regex re("<DataSet timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back({std::stod((*it)[1]), (*it)[2]});
  return out;
}

}  // namespace splat
