#pragma once
// What the plot script (pvplugin/scripts/splat_plots.py) needs to know about each run beside its
// tables: the case's dimension, droplet, the flattening correlation that applies (3D only: every
// correlation is for axisymmetric spreading) and the Neumann front of its material on its substrate
// (an isothermal substrate below the melting point only). `splatsph metrics --plot` hands it one
// run, `splatsph compare` several.
#include <string>
#include <vector>

namespace splat {

struct PlotRun {
  std::string label;            ///< legend entry
  std::string metrics_csv;      ///< `splatsph metrics` table
  std::string diagnostics_csv;  ///< the run's diagnostics.csv ("" when the run folder has none)
  std::string case_file;        ///< the run's case.resolved.toml ("" when the run folder has none)
};

/// The plot script's input file (JSON text): {"runs": [{label, metrics_csv, diagnostics_csv,
/// dimension, diameter, correlation: {label, value} | null, correlation_note, neumann:
/// {lambda, alpha_s, label} | null, neumann_note}], "output": output_dir}.
std::string plotInputsJson(const std::vector<PlotRun>& runs, const std::string& output_dir);

/// The run folder's files for a run index RUN.pvd: label = the folder's name.
PlotRun plotRunOf(const std::string& pvd, const std::string& metrics_csv);

}  // namespace splat
