#include "physics/surface/CalibrationFile.h"

#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "case/Schema.h"
#include "common/Error.h"

namespace splat {

double CalibrationRelation::sigmaPerStrengthAt(double dx) const {
  return sigma_per_strength * std::pow(spacing / dx, spacing_exponent);
}

const char* kernelKey(KernelType k) { return kernelName(k).c_str(); }

const char* surfaceModelKey(SurfaceTensionModel m) { return surfaceTensionName(m).c_str(); }

namespace {
template <class T>
T required(const toml::table& t, const std::string& key, const std::string& path) {
  const auto v = t[key].value<T>();
  if (!v) {
    const auto line = t.source().begin.line;
    throw CaseError(path, static_cast<int>(line), "relation." + key, "missing or of the wrong type");
  }
  return *v;
}
std::vector<double> numbers(const toml::table& t, const std::string& key) {
  std::vector<double> out;
  if (const auto* a = t[key].as_array())
    for (const auto& e : *a)
      if (auto d = e.value<double>()) out.push_back(*d);
  return out;
}
std::string list(const std::vector<double>& v) {
  std::ostringstream s;
  s << std::setprecision(10) << "[";
  for (std::size_t k = 0; k < v.size(); ++k) s << (k ? ", " : "") << v[k];
  s << "]";
  return s.str();
}
}  // namespace

std::vector<CalibrationRelation> readCalibrationFile(const std::string& path) {
  toml::table doc;
  try {
    doc = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw CaseError(path, static_cast<int>(e.source().begin.line), "physics.calibration_file",
                    std::string("cannot read the calibration file: ") + std::string(e.description()));
  }
  std::vector<CalibrationRelation> out;
  const auto* arr = doc["relation"].as_array();
  if (!arr) throw CaseError(path, 0, "relation", "no [[relation]] table in the calibration file");
  for (const auto& node : *arr) {
    const auto* t = node.as_table();
    if (!t) continue;
    CalibrationRelation r;
    r.model = required<std::string>(*t, "model", path);
    r.dimension = static_cast<int>(required<int64_t>(*t, "dimension", path));
    r.kernel = required<std::string>(*t, "kernel", path);
    r.smoothing_ratio = required<double>(*t, "smoothing_ratio", path);
    r.cutoff_ratio = required<double>(*t, "cutoff_ratio", path);
    r.sigma_ratio = (*t)["sigma_ratio"].value_or(1.0);
    r.spacing = required<double>(*t, "spacing", path);
    r.sigma_per_strength = required<double>(*t, "sigma_per_strength", path);
    r.spacing_exponent = required<double>(*t, "spacing_exponent", path);
    r.strength = (*t)["strength"].value_or(0.0);
    r.radii = numbers(*t, "radii");
    r.pressures = numbers(*t, "pressures");
    r.laplace_rel_error = (*t)["laplace_rel_error"].value_or(0.0);
    r.period_rel_error = (*t)["period_rel_error"].value_or(-1.0);
    r.contact_angle_deg = (*t)["contact_angle_deg"].value_or(-1.0);
    r.adhesion = (*t)["adhesion"].value_or(0.0);
    if (!(r.sigma_per_strength > 0) || !(r.spacing > 0))
      throw CaseError(path, 0, "relation.sigma_per_strength", "must be positive (spacing too)");
    out.push_back(r);
  }
  return out;
}

void writeCalibrationFile(const std::string& path, const std::vector<CalibrationRelation>& rel,
                          const std::string& header) {
  std::ofstream f(path);
  if (!f) throw OutputError("cannot write the calibration file " + path);
  f << std::setprecision(10);
  std::istringstream h(header);
  for (std::string line; std::getline(h, line);) f << "# " << line << "\n";
  for (const auto& r : rel) {
    f << "\n[[relation]]\n"
      << "model = \"" << r.model << "\"\n"
      << "dimension = " << r.dimension << "\n"
      << "kernel = \"" << r.kernel << "\"\n"
      << "smoothing_ratio = " << r.smoothing_ratio << "\n"
      << "cutoff_ratio = " << r.cutoff_ratio << "\n"
      << "sigma_ratio = " << r.sigma_ratio << "\n"
      << "spacing = " << r.spacing << "            # m\n"
      << "sigma_per_strength = " << r.sigma_per_strength << "   # sigma = C strength at this spacing\n"
      << "spacing_exponent = " << r.spacing_exponent << "     # C ~ (spacing/dx)^exponent elsewhere\n"
      << "strength = " << r.strength << "           # strength used in the calibration runs\n"
      << "radii = " << list(r.radii) << "   # m\n"
      << "pressures = " << list(r.pressures)
      << "   # Pa, interior mechanical pressure (EOS + pair virial) at `strength`\n"
      << "laplace_rel_error = " << r.laplace_rel_error << "\n"
      << "period_rel_error = " << r.period_rel_error << "\n"
      << "adhesion = " << r.adhesion << "\n"
      << "contact_angle_deg = " << r.contact_angle_deg << "\n";
  }
  if (!f) throw OutputError("error writing the calibration file " + path);
}

std::string calibrationPath(const Case& c) {
  const std::string& p = c.physics.calibration_file;
  if (p.empty()) return {};
  namespace fs = std::filesystem;
  // CaseReader resolves it against the case's folder already; cases built in code may not.
  if (fs::path(p).is_absolute() || c.source_file.empty() || fs::exists(p)) return p;
  return (fs::path(c.source_file).parent_path() / p).string();
}

CalibrationRelation findRelation(const Case& c, const std::string& path) {
  const std::string model = surfaceModelKey(c.physics.surface_tension);
  const std::string kernel = kernelKey(c.numerics.kernel);
  const bool lj = c.physics.surface_tension == SurfaceTensionModel::LennardJones;
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); };
  for (const auto& r : readCalibrationFile(path))
    if (r.model == model && r.dimension == c.dimension && r.kernel == kernel &&
        same(r.smoothing_ratio, c.numerics.smoothing_ratio) &&
        same(r.cutoff_ratio, c.physics.lj_cutoff_ratio) &&
        (!lj || same(r.sigma_ratio, c.physics.lj_sigma_ratio)))
      return r;
  std::ostringstream s;
  s << "no relation for model " << model << ", dimension " << c.dimension << ", kernel " << kernel
    << ", smoothing_ratio " << c.numerics.smoothing_ratio << ", cutoff_ratio " << c.physics.lj_cutoff_ratio
    << (lj ? ", sigma_ratio " + std::to_string(c.physics.lj_sigma_ratio) : std::string()) << " in " << path
    << "; run `splatsph calibrate` for it";
  throw CaseError(c.source_file, 0, "physics.calibration_file", s.str());
}

}  // namespace splat
