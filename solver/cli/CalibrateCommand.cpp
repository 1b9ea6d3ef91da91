// splatsph calibrate CASE.toml: static-drop calibration of the case's pairwise surface-tension model
// at its resolution and kernel (solver/app/Calibration.h); writes the strength <-> sigma relation
// file that physics.calibration_file points to.
#include <filesystem>
#include <iostream>

#include "Calibration.h"
#include "CaseOptions.h"
#include "Commands.h"
#include "common/Error.h"

namespace splat::cli {

void addCalibrateCommand(CLI::App& app, int& exit_code) {
  auto* cmd =
      app.add_subcommand("calibrate",
                         "calibrate the pairwise surface-tension force on static 2D/3D drops (Laplace "
                         "pressure, mode-2 period, contact angle) and write the relation file");
  auto opts = std::make_shared<CaseOptions>();
  opts->add(*cmd);
  auto out = std::make_shared<std::string>();
  auto settings = std::make_shared<CalibrationSettings>();
  auto append = std::make_shared<bool>(false);
  cmd->add_option("-o,--output", *out,
                  "relation file to write (default: the case's physics.calibration_file)");
  cmd->add_option("--radii", settings->radii_dx,
                  "static drop radii in spacings (default 2D: 8 11 15; 3D: 5 6.5 8)");
  cmd->add_option("--sigma", settings->target_sigma,
                  "target surface tension, N/m (default: material.surface_tension)");
  cmd->add_option("--sound-speed", settings->sound_speed, "c0 of the static drops, m/s")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--realisations", settings->realisations,
                  "static drops per radius, averaged (the first unperturbed, then fixed-seed perturbations)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--append", *append, "keep the file's relations for other models, dimensions and kernels");
  // Callbacks, not "!--no-x" flags: CLI11 prints those with a "{false}" default in --help.
  cmd->add_flag_callback(
      "--no-oscillation", [settings] { settings->oscillation = false; }, "skip the mode-2 oscillation");
  cmd->add_flag_callback(
      "--no-contact-angle", [settings] { settings->contact_angle = false; }, "skip the sessile drop");
  cmd->callback([opts, out, settings, append, &exit_code] {
    const Case c = opts->read();
    std::string path = *out;
    if (path.empty()) path = calibrationPath(c);
    if (path.empty())
      throw CaseError(c.source_file, 0, "physics.calibration_file", "not set: give --output FILE");
    const CalibrationResult res = calibrateSurfaceTension(c, *settings, std::cout);
    std::vector<CalibrationRelation> rel;
    if (*append && std::filesystem::exists(path))
      for (const auto& r : readCalibrationFile(path))
        if (!(r.model == res.relation.model && r.dimension == res.relation.dimension &&
              r.kernel == res.relation.kernel && r.smoothing_ratio == res.relation.smoothing_ratio &&
              r.cutoff_ratio == res.relation.cutoff_ratio))
          rel.push_back(r);
    rel.push_back(res.relation);
    writeCalibrationFile(
        path, rel,
        "Surface-tension calibration written by `splatsph calibrate` (docs/physics-models.md).\n"
        "sigma = sigma_per_strength x strength at `spacing`; case: " +
            c.source_file);
    std::cout << "wrote " << path << "\n";
    exit_code = kOk;
  });
}

}  // namespace splat::cli
