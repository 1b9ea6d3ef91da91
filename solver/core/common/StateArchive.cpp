#include "common/StateArchive.h"

#include <cstring>

namespace splat {

namespace {

constexpr char kMagic[8] = {'S', 'P', 'L', 'A', 'T', 'S', 'T', 'A'};
constexpr std::uint32_t kVersion = 1;
constexpr std::uint32_t kByteOrder = 0x01020304u;

template <class T>
void append(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

const char* typeName(int t) {
  switch (t) {
    case 1:
      return "numbers";
    case 2:
      return "integers";
    case 3:
      return "bytes";
    case 4:
      return "text";
  }
  return "unknown";
}

/// Reads fixed-size values from the file form, refusing to run past its end.
struct Cursor {
  const std::string& data;
  const std::string& source;
  std::size_t pos = 0;
  std::size_t end;
  template <class T>
  T read(const char* what) {
    T v;
    need(sizeof v, what);
    std::memcpy(&v, data.data() + pos, sizeof v);
    pos += sizeof v;
    return v;
  }
  std::string take(std::size_t n, const char* what) {
    need(n, what);
    std::string s = data.substr(pos, n);
    pos += n;
    return s;
  }
  void need(std::size_t n, const char* what) const {
    if (n > end - pos)
      throw StateError(source + ": truncated (" + what + " runs past the end at byte " + std::to_string(pos) +
                       " of " + std::to_string(data.size()) + ")");
  }
};

}  // namespace

std::uint64_t fnv1a64(const std::string& data) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : data) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

void StateArchive::putDoubles(const std::string& key, const double* values, std::size_t n) {
  entries_[key] = Entry{kDoubles, std::string(reinterpret_cast<const char*>(values), n * sizeof(double))};
}
void StateArchive::putInts(const std::string& key, const std::vector<std::int64_t>& v) {
  entries_[key] =
      Entry{kInts, std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(std::int64_t))};
}
void StateArchive::putBytes(const std::string& key, const std::vector<std::uint8_t>& v) {
  entries_[key] = Entry{kBytes, std::string(reinterpret_cast<const char*>(v.data()), v.size())};
}
void StateArchive::putText(const std::string& key, const std::string& text) {
  entries_[key] = Entry{kText, text};
}

const StateArchive::Entry& StateArchive::entry(const std::string& key, Type type) const {
  const auto it = entries_.find(key);
  if (it == entries_.end()) throw StateError(source_ + ": no '" + key + "' in the saved state");
  if (it->second.type != type)
    throw StateError(source_ + ": '" + key + "' holds " + typeName(it->second.type) + ", not " +
                     typeName(type));
  return it->second;
}

std::vector<double> StateArchive::doubles(const std::string& key) const {
  const Entry& e = entry(key, kDoubles);
  std::vector<double> v(e.data.size() / sizeof(double));
  if (!v.empty()) std::memcpy(v.data(), e.data.data(), v.size() * sizeof(double));
  return v;
}

void StateArchive::doublesInto(const std::string& key, double* out, std::size_t n) const {
  const Entry& e = entry(key, kDoubles);
  if (e.data.size() != n * sizeof(double))
    throw StateError(source_ + ": '" + key + "' holds " + std::to_string(e.data.size() / sizeof(double)) +
                     " numbers where this run has " + std::to_string(n));
  if (n) std::memcpy(out, e.data.data(), n * sizeof(double));
}

double StateArchive::getDouble(const std::string& key) const {
  double v;
  doublesInto(key, &v, 1);
  return v;
}

std::vector<std::int64_t> StateArchive::ints(const std::string& key) const {
  const Entry& e = entry(key, kInts);
  std::vector<std::int64_t> v(e.data.size() / sizeof(std::int64_t));
  if (!v.empty()) std::memcpy(v.data(), e.data.data(), v.size() * sizeof(std::int64_t));
  return v;
}

std::int64_t StateArchive::getInt(const std::string& key) const {
  const auto v = ints(key);
  if (v.size() != 1)
    throw StateError(source_ + ": '" + key + "' holds " + std::to_string(v.size()) + " integers, not 1");
  return v[0];
}

std::vector<std::uint8_t> StateArchive::bytes(const std::string& key) const {
  const Entry& e = entry(key, kBytes);
  return std::vector<std::uint8_t>(e.data.begin(), e.data.end());
}

std::string StateArchive::text(const std::string& key) const { return entry(key, kText).data; }

std::vector<std::string> StateArchive::keys(const std::string& prefix) const {
  std::vector<std::string> k;
  for (auto it = entries_.lower_bound(prefix);
       it != entries_.end() && it->first.compare(0, prefix.size(), prefix) == 0; ++it)
    k.push_back(it->first);
  return k;
}

std::string StateArchive::serialise() const {
  std::string out(kMagic, sizeof kMagic);
  append(out, kVersion);
  append(out, kByteOrder);
  append(out, static_cast<std::uint64_t>(entries_.size()));
  for (const auto& [key, e] : entries_) {
    append(out, static_cast<std::uint32_t>(key.size()));
    out += key;
    append(out, static_cast<std::uint8_t>(e.type));
    append(out, static_cast<std::uint64_t>(e.data.size()));
    out += e.data;
  }
  append(out, fnv1a64(out));
  return out;
}

StateArchive StateArchive::parse(const std::string& data, const std::string& source) {
  if (data.size() < sizeof kMagic || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0)
    throw StateError(source + ": not a SplatSPH state file (it does not start with SPLATSTA)");
  if (data.size() < sizeof kMagic + 16 + sizeof(std::uint64_t))
    throw StateError(source + ": truncated (" + std::to_string(data.size()) + " bytes)");
  const std::size_t body = data.size() - sizeof(std::uint64_t);
  std::uint64_t stored;
  std::memcpy(&stored, data.data() + body, sizeof stored);
  Cursor c{data, source, sizeof kMagic, body};
  const auto version = c.read<std::uint32_t>("the version");
  if (version != kVersion)
    throw StateError(source + ": state format version " + std::to_string(version) +
                     "; this splatsph reads version " + std::to_string(kVersion));
  if (c.read<std::uint32_t>("the byte order") != kByteOrder)
    throw StateError(source + ": written on a machine of the other byte order");
  StateArchive a;
  a.source_ = source;
  const auto n = c.read<std::uint64_t>("the entry count");
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto len = c.read<std::uint32_t>("a key length");
    std::string key = c.take(len, "a key");
    const auto type = c.read<std::uint8_t>("a type");
    if (type < kDoubles || type > kText) throw StateError(source + ": '" + key + "' has an unknown type");
    const auto size = c.read<std::uint64_t>("a size");
    a.entries_[key] = Entry{static_cast<Type>(type), c.take(size, "a value")};
  }
  if (c.pos != body)
    throw StateError(source + ": " + std::to_string(body - c.pos) + " stray bytes after the last entry");
  // Last, so that a fuzzer's inputs reach the entry parser above (a damaged file fails either way).
  if (fnv1a64(data.substr(0, body)) != stored)
    throw StateError(source + ": checksum mismatch (the file is damaged or incomplete)");
  return a;
}

}  // namespace splat
