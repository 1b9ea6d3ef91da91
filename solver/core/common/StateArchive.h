#pragma once
// A named set of exact binary values: the state of a run that a checkpoint holds (app/Checkpoint.h).
// Doubles are stored bit for bit, so a state read back is the state written. The file form carries a
// magic, a format version, the byte order and a 64-bit FNV-1a checksum, so a truncated or foreign file
// is refused with what is wrong instead of being read as a state.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace splat {

/// A state that cannot be read back: names the source (file) and the key or what is wrong.
class StateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateArchive {
 public:
  void putDoubles(const std::string& key, const double* values, std::size_t n);
  void putDoubles(const std::string& key, const std::vector<double>& v) {
    putDoubles(key, v.data(), v.size());
  }
  void putDouble(const std::string& key, double v) { putDoubles(key, &v, 1); }
  void putInts(const std::string& key, const std::vector<std::int64_t>& v);
  void putInt(const std::string& key, std::int64_t v) { putInts(key, std::vector<std::int64_t>{v}); }
  void putBytes(const std::string& key, const std::vector<std::uint8_t>& v);
  void putText(const std::string& key, const std::string& text);

  bool has(const std::string& key) const { return entries_.count(key) > 0; }
  /// Readers throw StateError naming the key when it is missing or holds another type; the
  /// overloads with `n` also when it does not hold exactly n values.
  std::vector<double> doubles(const std::string& key) const;
  void doublesInto(const std::string& key, double* out, std::size_t n) const;
  double getDouble(const std::string& key) const;
  std::vector<std::int64_t> ints(const std::string& key) const;
  std::int64_t getInt(const std::string& key) const;
  std::vector<std::uint8_t> bytes(const std::string& key) const;
  std::string text(const std::string& key) const;
  /// The keys that start with `prefix`, in order.
  std::vector<std::string> keys(const std::string& prefix = "") const;

  /// The file form.
  std::string serialise() const;
  /// Reads the file form; `source` names it in errors.
  static StateArchive parse(const std::string& data, const std::string& source);

 private:
  enum Type : std::uint8_t { kDoubles = 1, kInts = 2, kBytes = 3, kText = 4 };
  struct Entry {
    Type type;
    std::string data;
  };
  const Entry& entry(const std::string& key, Type type) const;
  std::map<std::string, Entry> entries_;
  std::string source_ = "state";
};

/// 64-bit FNV-1a of a byte string (checksums; identifies a case text).
std::uint64_t fnv1a64(const std::string& data);

}  // namespace splat
