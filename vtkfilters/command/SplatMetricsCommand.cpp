#include "SplatMetricsCommand.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkNew.h"
#include "vtkPVDReader.h"
#include "vtkSplatMetrics.h"
#include "vtkTable.h"
#include "vtkXMLPolyDataReader.h"

#include "metrics/MetricsTable.h"

namespace splat {
namespace {

namespace fs = std::filesystem;

// Collects the text of VTK error events, which otherwise only reach the output window.
struct ErrorCollector {
  std::string text;
  vtkNew<vtkCallbackCommand> callback;
  ErrorCollector() {
    callback->SetClientData(this);
    callback->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
      auto* self = static_cast<ErrorCollector*>(client);
      if (call) self->text += (self->text.empty() ? "" : "; ") + std::string(static_cast<const char*>(call));
    });
  }
  void watch(vtkAlgorithm* a) {
    a->AddObserver(vtkCommand::ErrorEvent, callback);
  }
};

metrics::MetricsTable toTable(vtkTable* t) {
  metrics::MetricsTable out;
  for (vtkIdType c = 0; c < t->GetNumberOfColumns(); ++c) out.names.emplace_back(t->GetColumnName(c));
  for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r) {
    std::vector<double> row;
    for (vtkIdType c = 0; c < t->GetNumberOfColumns(); ++c)
      row.push_back(vtkDataArray::SafeDownCast(t->GetColumn(c))->GetTuple1(r));
    out.rows.push_back(std::move(row));
  }
  return out;
}

void writeFile(const fs::path& path, const std::string& what, const std::function<void(std::ostream&)>& body) {
  std::ofstream out(path);
  if (!out) throw MetricsOutputError("metrics: cannot write the " + what + " '" + path.string() + "'");
  body(out);
  out.flush();
  if (!out) throw MetricsOutputError("metrics: writing the " + what + " '" + path.string() + "' failed");
}

std::string show(const nlohmann::json& v) { return v.is_null() ? "n/a" : v.dump(); }

}  // namespace

int runMetricsCommand(const std::string& input, const std::string& csv, const std::string& json, std::ostream& log) {
  const fs::path in(input);
  if (!fs::is_regular_file(in)) throw MetricsInputError("metrics: input file '" + input + "' does not exist");
  const std::string ext = in.extension().string();
  const fs::path dir = in.has_parent_path() ? in.parent_path() : fs::path(".");
  const fs::path csvPath = csv.empty() ? dir / "metrics.csv" : fs::path(csv);
  const fs::path jsonPath = json.empty() ? dir / "metrics_summary.json" : fs::path(json);

  ErrorCollector errors;
  vtkNew<vtkSplatMetrics> metricsFilter;
  errors.watch(metricsFilter);
  vtkNew<vtkPVDReader> pvd;
  vtkNew<vtkXMLPolyDataReader> vtp;
  if (ext == ".pvd") {
    pvd->SetFileName(input.c_str());
    errors.watch(pvd);
    pvd->UpdateInformation();
    vtkInformation* info = pvd->GetOutputInformation(0);
    const int steps = info && info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS())
                          ? info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) : 0;
    if (!errors.text.empty() || steps < 1)
      throw MetricsInputError("metrics: '" + input + "' is not a readable .pvd series" +
                              (errors.text.empty() ? " (no time steps)" : ": " + errors.text));
    metricsFilter->SetInputConnection(pvd->GetOutputPort());
    metricsFilter->OverTimeOn();
  } else if (ext == ".vtp") {
    vtp->SetFileName(input.c_str());
    errors.watch(vtp);
    metricsFilter->SetInputConnection(vtp->GetOutputPort());
  } else {
    throw MetricsInputError("metrics: input '" + input + "' has extension '" + ext + "' (allowed: .pvd, .vtp)");
  }
  metricsFilter->Update();
  vtkTable* table = metricsFilter->GetOutput();
  if (!errors.text.empty() || !table || table->GetNumberOfRows() == 0)
    throw MetricsInputError("metrics: cannot compute the metrics of '" + input + "': " +
                            (errors.text.empty() ? "no frame was read" : errors.text));

  const metrics::MetricsTable t = toTable(table);
  const nlohmann::json summary = metrics::summarize(t);
  writeFile(csvPath, "metrics table", [&](std::ostream& o) { metrics::writeCsv(t, o); });
  writeFile(jsonPath, "metrics summary", [&](std::ostream& o) { o << summary.dump(2) << '\n'; });

  log << "metrics: " << t.rows.size() << " frame(s) of " << input << "\n"
      << "  table   " << csvPath.string() << "\n"
      << "  summary " << jsonPath.string() << "\n"
      << "  flattening ratio final " << show(summary["flattening_ratio_final"]) << ", max "
      << show(summary["flattening_ratio_max"]) << "; aspect ratio final " << show(summary["aspect_ratio_final"]) << "\n"
      << "  splashed " << show(summary["splashed"]) << ", fragments " << show(summary["fragments"])
      << ", ejected mass fraction " << show(summary["ejected_mass_fraction"]) << "\n"
      << "  solidification time " << show(summary["solidification_time"]) << ", front height final "
      << show(summary["front_height_final"]) << "\n";
  return 0;
}

}  // namespace splat
