#include "case/CaseReader.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#define TOML_EXCEPTIONS 1
#include <toml++/toml.h>

#include "case/CaseValidation.h"
#include "case/ModelPreset.h"
#include "case/QualityPreset.h"
#include "case/Schema.h"
#include "common/Error.h"

namespace splat {
namespace fs = std::filesystem;

namespace {

const char* typeName(KeyType t) {
  switch (t) {
    case KeyType::Number:
      return "a number";
    case KeyType::Integer:
      return "an integer";
    case KeyType::Bool:
      return "true or false";
    case KeyType::String:
      return "a string";
    case KeyType::Enum:
      return "one of the names listed";
    case KeyType::Vec3:
      return "an array of 3 numbers [x, y, z]";
  }
  return "?";
}

template <class T>
std::string allowedText(const KeySpec<T>& k) {
  std::ostringstream o;
  if (k.type == KeyType::Enum) {
    o << "one of";
    for (std::size_t i = 0; i < k.choices.size(); ++i) o << (i ? ", " : " ") << '"' << k.choices[i] << '"';
    return o.str();
  }
  o << typeName(k.type);
  if (k.type == KeyType::Number || k.type == KeyType::Integer) {
    const bool lo = std::isfinite(k.min), hi = std::isfinite(k.max);
    if (lo && hi)
      o << " in " << (k.min_exclusive ? "(" : "[") << k.min << ", " << k.max << "]";
    else if (lo)
      o << (k.min_exclusive ? " > " : " >= ") << k.min;
    else if (hi)
      o << " <= " << k.max;
    if (!k.unit.empty() && k.unit != "deg") o << " " << k.unit;
    if (k.unit == "deg") o << " degrees";
  }
  return o.str();
}

/// Where a value came from, for messages.
struct Origin {
  std::string file;
  int line = 0;
};

class Reader {
 public:
  Reader(std::string file, std::set<std::string> overridden)
      : file_(std::move(file)), overridden_(std::move(overridden)) {}

  Origin origin(const toml::node& n, const std::string& path) const {
    if (overridden_.count(path)) return {"command line --set " + path, 0};
    return {file_, static_cast<int>(n.source().begin.line)};
  }

  [[noreturn]] void fail(const toml::node& n, const std::string& path, const std::string& what) const {
    const Origin o = origin(n, path);
    throw CaseError(o.file, o.line, path, what);
  }

  /// Converts node to the key's type, checks range, stores it.
  template <class T>
  void apply(const KeySpec<T>& k, const toml::node& n, const std::string& fullpath, T& target,
             std::map<std::string, int>& lines) {
    KeyValue v;
    const std::string allowed = allowedText(k);
    switch (k.type) {
      case KeyType::Number: {
        double x;
        if (auto d = n.as_floating_point())
          x = d->get();
        else if (auto i = n.as_integer())
          x = static_cast<double>(i->get());
        else
          fail(n, fullpath, "expected " + allowed);
        check(k, x, n, fullpath, allowed);
        v = x * k.scale;
        break;
      }
      case KeyType::Integer: {
        auto i = n.as_integer();
        if (!i) fail(n, fullpath, "expected " + allowed);
        check(k, static_cast<double>(i->get()), n, fullpath, allowed);
        v = static_cast<long>(i->get());
        break;
      }
      case KeyType::Bool: {
        auto b = n.as_boolean();
        if (!b) fail(n, fullpath, "expected " + allowed);
        v = b->get();
        break;
      }
      case KeyType::String: {
        auto s = n.as_string();
        if (!s) fail(n, fullpath, "expected " + allowed);
        v = s->get();
        break;
      }
      case KeyType::Enum: {
        auto s = n.as_string();
        if (!s) fail(n, fullpath, "expected a name, " + allowed);
        bool ok = false;
        for (const auto& c : k.choices) ok = ok || c == s->get();
        if (!ok) fail(n, fullpath, "unknown value \"" + s->get() + "\"; allowed: " + allowed);
        v = s->get();
        break;
      }
      case KeyType::Vec3: {
        auto a = n.as_array();
        if (!a || a->size() != 3) fail(n, fullpath, "expected " + allowed);
        Vec3 x{};
        for (std::size_t i = 0; i < 3; ++i) {
          const toml::node& e = *a->get(i);
          if (auto d = e.as_floating_point())
            x[i] = d->get();
          else if (auto in = e.as_integer())
            x[i] = static_cast<double>(in->get());
          else
            fail(n, fullpath, "expected " + allowed);
          if (!std::isfinite(x[i])) fail(n, fullpath, "components must be finite");
        }
        v = x;
        break;
      }
    }
    k.set(target, v);
    lines[fullpath] = origin(n, fullpath).line;
  }

  template <class T>
  void check(const KeySpec<T>& k, double x, const toml::node& n, const std::string& path,
             const std::string& allowed) const {
    if (!std::isfinite(x)) fail(n, path, "value must be finite; expected " + allowed);
    const bool below = k.min_exclusive ? !(x > k.min) : x < k.min;
    if (below || x > k.max) {
      std::ostringstream o;
      o << "value " << x << " is out of range; expected " << allowed;
      fail(n, path, o.str());
    }
  }

  /// Walks a table against a schema; prefix is the dotted path of the table.
  template <class T>
  void readTable(const toml::table& tbl, const Schema<T>& schema, const std::string& prefix, T& target,
                 std::map<std::string, int>& lines, const std::set<std::string>& table_arrays = {}) {
    for (auto&& [key, node] : tbl) {
      const std::string path =
          prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
      if (table_arrays.count(path)) continue;
      if (const auto* k = schema.find(path)) {
        apply(*k, node, path, target, lines);
      } else if (node.is_table() && hasPrefix(schema, path + ".")) {
        readTable(*node.as_table(), schema, path, target, lines, table_arrays);
      } else {
        const Origin o = overridden_.count(path) ? Origin{"command line --set " + path, 0}
                                                 : Origin{file_, static_cast<int>(key.source().begin.line)};
        throw CaseError(
            o.file, o.line, path,
            "unknown key" + suggestion(schema, path) + " (every key is listed in docs/case-format.md)");
      }
    }
  }

  template <class T>
  static bool hasPrefix(const Schema<T>& s, const std::string& p) {
    for (const auto& k : s.keys())
      if (k.path.compare(0, p.size(), p) == 0) return true;
    return false;
  }

  template <class T>
  static std::string suggestion(const Schema<T>& s, const std::string& path) {
    const auto dot = path.rfind('.');
    const std::string section = dot == std::string::npos ? "" : path.substr(0, dot + 1);
    std::string out;
    int n = 0;
    for (const auto& k : s.keys()) {
      if (k.path.compare(0, section.size(), section) != 0) continue;
      if (section.empty() && k.path.find('.') != std::string::npos) continue;
      out += (n++ ? ", " : "") + k.path.substr(section.size());
    }
    if (out.empty()) return "";
    return "; allowed here: " + out;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::set<std::string> overridden_;
};

/// Parses an override's value as TOML; bare words become strings.
toml::table overrideValue(const KeyOverride& o) {
  try {
    return toml::parse("v = " + o.value);
  } catch (const toml::parse_error&) {
    toml::table t;
    t.insert("v", o.value);
    return t;
  }
}

void applyOverrides(toml::table& root, const std::vector<KeyOverride>& overrides) {
  for (const auto& o : overrides) {
    toml::table* t = &root;
    std::string rest = o.path;
    for (std::size_t dot; (dot = rest.find('.')) != std::string::npos; rest = rest.substr(dot + 1)) {
      const std::string part = rest.substr(0, dot);
      auto* child = t->get(part);
      if (!child) {
        t->insert(part, toml::table{});
        child = t->get(part);
      }
      if (!child->is_table())
        throw CaseError("command line --set " + o.path, 0, o.path, "'" + part + "' is not a table");
      t = child->as_table();
    }
    toml::table v = overrideValue(o);
    t->insert_or_assign(rest, *v.get("v"));
  }
}

template <class T>
void readArrayOfTables(Reader& r, const toml::table& root, const std::string& name, const Schema<T>& schema,
                       std::vector<T>& out, std::map<std::string, int>& lines) {
  const toml::node* n = root.get(name);
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) r.fail(*n, name, "expected an array of tables ([[" + name + "]])");
  for (std::size_t i = 0; i < a->size(); ++i) {
    T item{};
    Reader sub(r.file(), {});
    sub.readTable(*a->get(i)->as_table(), schema, "", item, lines);
    out.push_back(item);
  }
}

Case readFromTable(toml::table root, const std::string& file, const std::string& base_dir,
                   const std::vector<KeyOverride>& overrides) {
  // An empty file is a mistake (a wrong path, an unsaved editor), not a request for the defaults.
  if (root.empty())
    throw CaseError(file, 0, "",
                    "the case file has no keys; copy one from cases/ (every key is listed in "
                    "docs/case-format.md)");
  std::set<std::string> overridden;
  for (const auto& o : overrides) {
    if (!caseSchema().find(o.path))
      throw CaseError("command line --set " + o.path, 0, o.path,
                      "unknown key (every key is listed in docs/case-format.md)");
    overridden.insert(o.path);
  }
  applyOverrides(root, overrides);
  // A model preset fills in only the keys the file and --set leave out (case/ModelPreset.h).
  if (const toml::node* m = root.get("model"); m && m->is_string()) {
    std::vector<KeyOverride> unset;
    for (auto& k : modelPresetKeys(m->as_string()->get()))
      if (!root.at_path(k.path).node()) unset.push_back(std::move(k));
    applyOverrides(root, unset);
  }
  if (const toml::node* q = root.get("quality"); q && q->is_string()) {
    const toml::node* d = root.get("dimension");
    const int dim = d && d->is_integer() ? static_cast<int>(d->as_integer()->get()) : 2;
    std::vector<KeyOverride> unset;
    for (auto& k : qualityPresetKeys(q->as_string()->get(), dim))
      if (!root.at_path(k.path).node()) unset.push_back(std::move(k));
    applyOverrides(root, unset);
  }

  Case c;
  c.source_file = file;
  std::map<std::string, int> lines;
  Reader r(file, overridden);

  // The material file first, so that the case's own material keys override it.
  if (const toml::node* m = root.at_path("material.file").node()) {
    if (!m->is_string()) r.fail(*m, "material.file", "expected a string path");
    const fs::path mpath = (fs::path(base_dir) / m->as_string()->get()).lexically_normal();
    if (!fs::exists(mpath))
      r.fail(*m, "material.file", "material file '" + mpath.string() + "' does not exist");
    if (fs::is_directory(mpath))
      r.fail(*m, "material.file", "'" + mpath.string() + "' is a folder; expected a material .toml file");
    toml::table mt;
    try {
      mt = toml::parse_file(mpath.string());
    } catch (const toml::parse_error& e) {
      throw CaseError(mpath.string(), static_cast<int>(e.source().begin.line), "",
                      std::string(e.description()));
    }
    Reader mr(mpath.string(), {});
    std::map<std::string, int> mlines;
    mr.readTable(mt, materialSchema(), "", c.material, mlines);
    // A material file is the whole material: a key it lacks would silently keep the built-in YSZ value.
    std::string missing;
    for (const auto& k : materialSchema().keys())
      if (!mlines.count(k.path)) missing += (missing.empty() ? "" : ", ") + k.path;
    if (!missing.empty())
      throw CaseError(mpath.string(), 0, "",
                      "incomplete material file (material.file of " + file + "): missing " + missing +
                          " (a material file must give every property; see cases/materials/ysz.toml)");
  }

  r.readTable(root, caseSchema(), "", c, lines, {"fluid_box", "wall_box"});
  readArrayOfTables(r, root, "fluid_box", fluidBoxSchema(), c.fluid_boxes, lines);
  readArrayOfTables(r, root, "wall_box", wallBoxSchema(), c.wall_boxes, lines);
  if (!c.material_file.empty())
    c.material_file = (fs::path(base_dir) / c.material_file).lexically_normal().string();
  if (!c.physics.calibration_file.empty())
    c.physics.calibration_file =
        (fs::path(base_dir) / c.physics.calibration_file).lexically_normal().string();
  if (c.output.directory.empty()) c.output.directory = "out/" + c.name;

  validateCase(c, [&](const std::string& key) {
    if (overridden.count(key)) return std::make_pair("command line --set " + key, 0);
    auto it = lines.find(key);
    return std::make_pair(file, it == lines.end() ? 0 : it->second);
  });
  return c;
}

template <class T>
std::string valueText(const KeySpec<T>& k, const T& t) {
  std::ostringstream o;
  o.precision(12);
  const KeyValue v = k.get(t);
  switch (k.type) {
    case KeyType::Number:
      o << std::get<double>(v) / k.scale;
      break;
    case KeyType::Integer:
      o << std::get<long>(v);
      break;
    case KeyType::Bool:
      o << (std::get<bool>(v) ? "true" : "false");
      break;
    case KeyType::String:
    case KeyType::Enum:
      o << toml::value<std::string>(std::get<std::string>(v));
      break;
    case KeyType::Vec3: {
      const auto& a = std::get<Vec3>(v);
      o << "[" << a[0] << ", " << a[1] << ", " << a[2] << "]";
      break;
    }
  }
  return o.str();
}

template <class T>
void writeSections(std::ostringstream& o, const Schema<T>& s, const T& t, const std::string& skip_key = "") {
  std::string section;
  for (const auto& k : s.keys()) {
    if (k.path == skip_key) continue;
    const auto dot = k.path.rfind('.');
    const std::string sec = dot == std::string::npos ? "" : k.path.substr(0, dot);
    if (sec != section) {
      o << "\n[" << sec << "]\n";
      section = sec;
    }
    o << k.path.substr(dot == std::string::npos ? 0 : dot + 1) << " = " << valueText(k, t) << "\n";
  }
}

template <class T>
void markdownTable(std::ostringstream& o, const Schema<T>& s, const T& defaults, const std::string& prefix) {
  o << "| key | type / allowed | unit | default | meaning |\n|---|---|---|---|---|\n";
  for (const auto& k : s.keys()) {
    std::string allowed = allowedText(k);
    o << "| `" << prefix << k.path << "` | " << allowed << " | " << k.unit << " | `" << valueText(k, defaults)
      << "` | " << k.doc << " |\n";
  }
}

}  // namespace

KeyOverride numberOverride(const std::string& path, double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return KeyOverride{path, buf};
}

KeyOverride parseOverride(const std::string& argument) {
  // 'key = value' as a shell passes it quoted: the spaces around the key and the value are not part
  // of either.
  const auto trim = [](const std::string& s) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  const auto eq = argument.find('=');
  const std::string key = eq == std::string::npos ? std::string() : trim(argument.substr(0, eq));
  if (key.empty()) throw CaseError("command line --set", 0, argument, "expected key.path=value");
  return {key, trim(argument.substr(eq + 1))};
}

Case readCase(const std::string& path, const std::vector<KeyOverride>& overrides) {
  if (!fs::exists(path)) throw CaseError(path, 0, "", "case file does not exist");
  if (fs::is_directory(path)) throw CaseError(path, 0, "", "is a folder, expected a .toml case file");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw CaseError(path, static_cast<int>(e.source().begin.line), "",
                    "TOML syntax: " + std::string(e.description()));
  }
  const std::string base = fs::path(path).parent_path().string();
  return readFromTable(std::move(root), path, base.empty() ? "." : base, overrides);
}

Case readCaseString(const std::string& text, const std::string& name,
                    const std::vector<KeyOverride>& overrides, const std::string& base_dir) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw CaseError(name, static_cast<int>(e.source().begin.line), "",
                    "TOML syntax: " + std::string(e.description()));
  }
  return readFromTable(std::move(root), name, base_dir, overrides);
}

std::string resolvedCaseToml(const Case& c) {
  std::ostringstream o;
  o << "# Resolved case written by splatsph: every key with the value used";
  if (!c.material_file.empty())
    o << "\n# material read from " << c.material_file << " (written inline below)";
  o << "\n";
  // top-level keys first
  for (const auto& k : caseSchema().keys())
    if (k.path.find('.') == std::string::npos) o << k.path << " = " << valueText(k, c) << "\n";
  Schema<Case> rest;
  for (const auto& k : caseSchema().keys())
    if (k.path.find('.') != std::string::npos && k.path != "material.file") rest.add(k);
  writeSections(o, rest, c);
  for (const auto& b : c.fluid_boxes) {
    o << "\n[[fluid_box]]\n";
    for (const auto& k : fluidBoxSchema().keys()) o << k.path << " = " << valueText(k, b) << "\n";
  }
  for (const auto& b : c.wall_boxes) {
    o << "\n[[wall_box]]\n";
    for (const auto& k : wallBoxSchema().keys()) o << k.path << " = " << valueText(k, b) << "\n";
  }
  return o.str();
}

std::string caseFormatMarkdown() {
  std::ostringstream o;
  o << "# Case file format (format_version = 1)\n\n"
       "Generated from the schema in `solver/core/case/CaseSchema.cpp` by the unit test\n"
       "`CaseReader.FormatDocIsCurrent` (run it with SPLAT_UPDATE_DOCS=1), which keeps both identical.\n\n"
       "Case files are TOML. Units are SI; angles are in degrees. Enums are given by name.\n"
       "Vectors are in frame axes `[x, y, z]`: the substrate is the plane z = 0 with normal +z, the\n"
       "tangential impact velocity points along +x, and 2D runs lie in the x-z plane (y = 0).\n"
       "Unknown keys, wrong types and out-of-range values are rejected with `file:line`, the key and\n"
       "what is allowed. Any key can be overridden from the command line with\n"
       "`--set key.path=value` (TOML syntax for the value; a bare word is a string).\n"
       "The resolved case, with every key, is written as `case.resolved.toml` next to the output.\n\n"
       "## Keys\n\n";
  markdownTable(o, caseSchema(), Case{}, "");
  o << "\n## `[[fluid_box]]` (array of tables): blocks of fluid for validation scenes\n\n";
  markdownTable(o, fluidBoxSchema(), FluidBox{}, "");
  o << "\n## `[[wall_box]]` (array of tables): containers of fixed wall particles\n\n";
  markdownTable(o, wallBoxSchema(), WallBox{}, "");
  o << "\n## Material files (`cases/materials/*.toml`)\n\n"
       "A material file holds the `material.*` keys without the prefix; keys in the case's\n"
       "`[material]` table override it.\n";
  return o.str();
}

}  // namespace splat
