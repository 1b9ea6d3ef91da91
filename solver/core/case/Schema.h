#pragma once
// A declarative list of case-file keys bound to fields of a struct T.
// One table serves reading (type and range checks), writing the resolved case, and docs/case-format.md.
#include <functional>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "case/Case.h"
#include "kernel/KernelConstants.h"

namespace splat {

/// A key's value as it travels between TOML and the struct.
using KeyValue = std::variant<double, long, bool, std::string, Vec3>;

enum class KeyType { Number, Integer, Bool, String, Enum, Vec3 };

template <class T>
struct KeySpec {
  std::string path;  ///< dotted key, e.g. "droplet.diameter"
  KeyType type = KeyType::Number;
  std::string unit;  ///< SI unit shown in the docs ("m", "K", "deg", "")
  std::string doc;   ///< one line for docs/case-format.md
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;        ///< value must be > min (not >=)
  std::vector<std::string> choices;  ///< Enum: names in the order of the enum's values
  double scale = 1.0;                ///< file value x scale = stored value (degrees -> radians)
  std::function<KeyValue(const T&)> get;
  std::function<void(T&, const KeyValue&)> set;
};

template <class T>
class Schema {
 public:
  const std::vector<KeySpec<T>>& keys() const { return keys_; }
  KeySpec<T>& add(KeySpec<T> k) {
    keys_.push_back(std::move(k));
    return keys_.back();
  }
  const KeySpec<T>* find(const std::string& path) const {
    for (const auto& k : keys_)
      if (k.path == path) return &k;
    return nullptr;
  }

  /// A real number in [min, max] (or (min, max] with min_exclusive).
  KeySpec<T>& number(std::string path, std::function<double&(T&)> ref, std::string unit, std::string doc,
                     double min = -inf(), double max = inf(), bool exclusive = false) {
    KeySpec<T> k;
    k.path = std::move(path);
    k.type = KeyType::Number;
    k.unit = std::move(unit);
    k.doc = std::move(doc);
    k.min = min;
    k.max = max;
    k.min_exclusive = exclusive;
    k.get = [ref](const T& t) { return KeyValue(ref(const_cast<T&>(t))); };
    k.set = [ref](T& t, const KeyValue& v) { ref(t) = std::get<double>(v); };
    keys_.push_back(std::move(k));
    return keys_.back();
  }
  /// An angle given in degrees in the file and stored in radians.
  KeySpec<T>& angle(std::string path, std::function<double&(T&)> ref, std::string doc, double min_deg,
                    double max_deg) {
    auto& k = number(std::move(path), ref, "deg", std::move(doc), min_deg, max_deg);
    k.scale = kPi / 180.0;
    return k;
  }
  template <class I>
  KeySpec<T>& integer(std::string path, std::function<I&(T&)> ref, std::string doc, double min = -inf(),
                      double max = inf()) {
    KeySpec<T> k;
    k.path = std::move(path);
    k.type = KeyType::Integer;
    k.doc = std::move(doc);
    k.min = min;
    k.max = max;
    k.get = [ref](const T& t) { return KeyValue(static_cast<long>(ref(const_cast<T&>(t)))); };
    k.set = [ref](T& t, const KeyValue& v) { ref(t) = static_cast<I>(std::get<long>(v)); };
    keys_.push_back(std::move(k));
    return keys_.back();
  }
  KeySpec<T>& boolean(std::string path, std::function<bool&(T&)> ref, std::string doc) {
    KeySpec<T> k;
    k.path = std::move(path);
    k.type = KeyType::Bool;
    k.doc = std::move(doc);
    k.get = [ref](const T& t) { return KeyValue(ref(const_cast<T&>(t))); };
    k.set = [ref](T& t, const KeyValue& v) { ref(t) = std::get<bool>(v); };
    keys_.push_back(std::move(k));
    return keys_.back();
  }
  KeySpec<T>& string(std::string path, std::function<std::string&(T&)> ref, std::string doc) {
    KeySpec<T> k;
    k.path = std::move(path);
    k.type = KeyType::String;
    k.doc = std::move(doc);
    k.get = [ref](const T& t) { return KeyValue(ref(const_cast<T&>(t))); };
    k.set = [ref](T& t, const KeyValue& v) { ref(t) = std::get<std::string>(v); };
    keys_.push_back(std::move(k));
    return keys_.back();
  }
  /// An enum chosen by name; `names` lists the enum's values in order.
  template <class E>
  KeySpec<T>& enumeration(std::string path, std::function<E&(T&)> ref, std::vector<std::string> names,
                          std::string doc) {
    KeySpec<T> k;
    k.path = std::move(path);
    k.type = KeyType::Enum;
    k.doc = std::move(doc);
    k.choices = names;
    k.get = [ref, names](const T& t) {
      return KeyValue(names.at(static_cast<std::size_t>(ref(const_cast<T&>(t)))));
    };
    k.set = [ref, names](T& t, const KeyValue& v) {
      const auto& s = std::get<std::string>(v);
      for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == s) ref(t) = static_cast<E>(i);
    };
    keys_.push_back(std::move(k));
    return keys_.back();
  }
  /// Three numbers in frame axes [x, y, z].
  KeySpec<T>& vec3(std::string path, std::function<Vec3&(T&)> ref, std::string unit, std::string doc) {
    KeySpec<T> k;
    k.path = std::move(path);
    k.type = KeyType::Vec3;
    k.unit = std::move(unit);
    k.doc = std::move(doc);
    k.get = [ref](const T& t) { return KeyValue(ref(const_cast<T&>(t))); };
    k.set = [ref](T& t, const KeyValue& v) { ref(t) = std::get<Vec3>(v); };
    keys_.push_back(std::move(k));
    return keys_.back();
  }

 private:
  static constexpr double inf() { return std::numeric_limits<double>::infinity(); }
  std::vector<KeySpec<T>> keys_;
};

/// The schemas of the case file (docs/case-format.md is generated from these).
const Schema<Case>& caseSchema();
const Schema<Material>& materialSchema();
const Schema<FluidBox>& fluidBoxSchema();
const Schema<WallBox>& wallBoxSchema();

/// The case-file name of value `value` of the enum key `path` of caseSchema(), e.g.
/// enumName("numerics.kernel", 1) == "wendland_c2": the schema is the one place enum names are
/// spelled. Throws std::logic_error when `path` is not an enum key or `value` is out of range.
const std::string& enumName(const std::string& path, int value);
inline const std::string& kernelName(KernelType k) {
  return enumName("numerics.kernel", static_cast<int>(k));
}
inline const std::string& surfaceTensionName(SurfaceTensionModel m) {
  return enumName("physics.surface_tension", static_cast<int>(m));
}

}  // namespace splat
