#pragma once
// The ParaView .pvd collection that indexes frames by exact physical time. Rewritten atomically
// after every frame, so a killed run always leaves a valid index of the frames on disk.
#include <string>
#include <vector>

namespace splat {

class PvdIndex {
 public:
  /// `path` is the .pvd file; frame file names are stored relative to its folder.
  explicit PvdIndex(std::string path) : path_(std::move(path)) {}
  /// Takes up the index of a run being restarted: keeps its first `keep` entries (a later frame the
  /// checkpoint does not cover is written again) and rewrites it. Throws OutputError when the index
  /// is unreadable or lists fewer frames.
  void resume(std::size_t keep);
  /// Adds a frame and rewrites the index (temporary file + rename).
  void add(double time, const std::string& relative_file);
  const std::string& path() const { return path_; }
  std::size_t size() const { return entries_.size(); }

  struct Entry {
    double time;
    std::string file;
  };
  const std::vector<Entry>& entries() const { return entries_; }
  /// Reads an existing index (tests, tools): throws OutputError when it is malformed.
  static std::vector<Entry> read(const std::string& path);

 private:
  void write() const;
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace splat
