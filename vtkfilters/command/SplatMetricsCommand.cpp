#include "SplatMetricsCommand.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <ostream>
#include <sstream>
#include <vector>

#include "metrics/MetricsTable.h"
#include "metrics/SplatMetrics.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"
#include "vtkSplatMetrics.h"
#include "vtkStringOutputWindow.h"
#include "vtkTable.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLPolyDataReader.h"

namespace splat {
namespace {

namespace fs = std::filesystem;

// "ERROR: In vtkSplatMetrics.cxx, line 138\nvtkSplatMetrics (0x55...): frame has no point array 'Kind'"
// -> "frame has no point array 'Kind'": the reason, without VTK's source location and object address.
std::string reasonOf(std::string msg) {
  if (msg.rfind("ERROR: In ", 0) == 0 && msg.find('\n') != std::string::npos)
    msg = msg.substr(msg.find('\n') + 1);
  if (const auto p = msg.find(" (0x"); p != std::string::npos && p < 64) {
    const auto q = msg.find("): ", p);
    if (q != std::string::npos) msg = msg.substr(q + 3);
  }
  while (!msg.empty() && std::isspace(static_cast<unsigned char>(msg.back()))) msg.pop_back();
  return msg;
}

// Collects the reasons of VTK error events, which otherwise only reach the output window. The
// executives' own "returned failure for request" dump (a dozen lines of vtkInformation) follows every
// such error and says nothing more: it is swallowed.
struct ErrorCollector {
  std::string text;
  vtkNew<vtkCallbackCommand> callback;
  vtkNew<vtkCallbackCommand> silence;
  ErrorCollector() {
    callback->SetClientData(this);
    callback->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
      auto* self = static_cast<ErrorCollector*>(client);
      if (call) self->text += (self->text.empty() ? "" : "; ") + reasonOf(static_cast<const char*>(call));
    });
    silence->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
  }
  void watch(vtkAlgorithm* a) {
    a->AddObserver(vtkCommand::ErrorEvent, callback);
    a->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, silence);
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

void writeFile(const fs::path& path, const std::string& what,
               const std::function<void(std::ostream&)>& body) {
  std::ofstream out(path);
  if (!out) throw MetricsOutputError("metrics: cannot write the " + what + " '" + path.string() + "'");
  body(out);
  out.flush();
  if (!out) throw MetricsOutputError("metrics: writing the " + what + " '" + path.string() + "' failed");
}

struct SeriesEntry {
  double time;    ///< the .pvd timestep (NaN for a lone .vtp: its TimeValue is used)
  fs::path file;  ///< the frame
};

// The DataSet entries of a .pvd collection, in time order; paths relative to the .pvd.
std::vector<SeriesEntry> readPvd(const fs::path& pvd) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(pvd.string().c_str());
  ErrorCollector errors;
  parser->AddObserver(vtkCommand::ErrorEvent, errors.callback);
  if (!parser->Parse() || !parser->GetRootElement())
    throw MetricsInputError("metrics: '" + pvd.string() + "' is not an XML .pvd file" +
                            (errors.text.empty() ? "" : ": " + errors.text));
  vtkXMLDataElement* collection = parser->GetRootElement()->FindNestedElementWithName("Collection");
  if (!collection) throw MetricsInputError("metrics: '" + pvd.string() + "' has no <Collection> element");
  std::vector<SeriesEntry> out;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = collection->GetNestedElement(i);
    if (std::string(e->GetName()) != "DataSet") continue;
    double t = 0.0;
    const char* file = e->GetAttribute("file");
    if (!file || !e->GetScalarAttribute("timestep", t))
      throw MetricsInputError("metrics: '" + pvd.string() + "': DataSet " + std::to_string(i) +
                              " needs 'timestep' and 'file' attributes");
    const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : pvd.parent_path() / file;
    out.push_back({t, path});
  }
  if (out.empty()) throw MetricsInputError("metrics: '" + pvd.string() + "' lists no DataSet");
  std::stable_sort(out.begin(), out.end(),
                   [](const SeriesEntry& a, const SeriesEntry& b) { return a.time < b.time; });
  return out;
}

// While it lives, whatever VTK would print to the terminal is kept here instead (the XML parser inside
// a reader reports through the output window, not through an observable algorithm): a failure then
// gives one line with its reason, not a page of VTK output before it.
class CapturedOutputWindow {
 public:
  CapturedOutputWindow()
      : previous_(vtkOutputWindow::GetInstance()), previous_level_(vtkLogger::GetCurrentVerbosityCutoff()) {
    vtkOutputWindow::SetInstance(window_);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);  // ParaView's VTK also logs each error itself
  }
  ~CapturedOutputWindow() {
    vtkOutputWindow::SetInstance(previous_);
    vtkLogger::SetStderrVerbosity(previous_level_);
  }
  CapturedOutputWindow(const CapturedOutputWindow&) = delete;
  CapturedOutputWindow& operator=(const CapturedOutputWindow&) = delete;
  /// The reason of the XML parser's error ("Error parsing XML in stream at line 53, ..."), if any.
  std::string parserError() const {
    const std::string text = window_->GetOutput();
    const auto p = text.find("Error parsing XML");
    if (p == std::string::npos) return "";
    return reasonOf(text.substr(p, text.find('\n', p) - p));
  }

 private:
  vtkSmartPointer<vtkOutputWindow> previous_;
  vtkLogger::Verbosity previous_level_;
  vtkNew<vtkStringOutputWindow> window_;
};

// One metrics row (vtkSplatMetrics) of a frame; fills `names` on the first call.
std::vector<double> frameRow(const SeriesEntry& entry, std::vector<std::string>& names) {
  CapturedOutputWindow output;
  if (!fs::is_regular_file(entry.file)) {
    std::ostringstream when;
    if (!std::isnan(entry.time)) when << " (listed at t = " << entry.time << " s)";
    throw MetricsInputError("metrics: frame '" + entry.file.string() + "'" + when.str() + " does not exist");
  }
  ErrorCollector errors;
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(entry.file.string().c_str());
  errors.watch(reader);
  vtkNew<vtkSplatMetrics> filter;
  filter->SetController(nullptr);  // the command reads every frame whole
  errors.watch(filter);
  filter->SetInputConnection(reader->GetOutputPort());
  filter->Update();
  vtkTable* table = filter->GetOutput();
  if (!errors.text.empty() || table->GetNumberOfRows() != 1) {
    const std::string parser = output.parserError();
    throw MetricsInputError("metrics: frame '" + entry.file.string() + "': " +
                            (!parser.empty()       ? "not a complete .vtp file (" + parser + ")"
                             : errors.text.empty() ? "no metrics computed"
                                                   : errors.text));
  }
  const metrics::MetricsTable one = toTable(table);
  if (names.empty()) names = one.names;
  std::vector<double> row = one.rows.front();
  if (!std::isnan(entry.time)) row[one.column("Time")] = entry.time;  // the exact .pvd time
  return row;
}

// A summary value for the log; a null one with its reason.
std::string show(const nlohmann::json& summary, const char* key) {
  const nlohmann::json& v = summary[key];
  if (!v.is_null()) return v.dump();
  const auto& why = summary["null_reasons"];
  return why.contains(key) ? "n/a (" + why[key].get<std::string>() + ")" : "n/a";
}

}  // namespace

int runMetricsCommand(const std::string& input, const std::string& csv, const std::string& json,
                      std::ostream& log) {
  const fs::path in(input);
  if (!fs::is_regular_file(in)) throw MetricsInputError("metrics: input file '" + input + "' does not exist");
  const std::string ext = in.extension().string();
  const fs::path dir = in.has_parent_path() ? in.parent_path() : fs::path(".");
  const fs::path csvPath = csv.empty() ? dir / "metrics.csv" : fs::path(csv);
  const fs::path jsonPath = json.empty() ? dir / "metrics_summary.json" : fs::path(json);

  std::vector<SeriesEntry> series;
  if (ext == ".pvd")
    series = readPvd(in);
  else if (ext == ".vtp")
    series.push_back({std::numeric_limits<double>::quiet_NaN(), in});
  else
    throw MetricsInputError("metrics: input '" + input + "' has extension '" + ext +
                            "' (allowed: .pvd, .vtp)");

  metrics::MetricsTable t;
  for (const SeriesEntry& entry : series) {
    const std::vector<double> row = frameRow(entry, t.names);
    t.rows.push_back(row);
  }
  // dD/dt between consecutive frames, as vtkSplatMetrics computes it over time.
  const std::size_t time = t.column("Time"), diameter = t.column("EffectiveDiameter"),
                    speed = t.column("SpreadingSpeed");
  for (std::size_t r = 1; r < t.rows.size(); ++r)
    t.rows[r][speed] = metrics::spreadingSpeed(t.rows[r][time], t.rows[r][diameter], t.rows[r - 1][time],
                                               t.rows[r - 1][diameter]);
  const nlohmann::json summary = metrics::summarize(t);
  writeFile(csvPath, "metrics table", [&](std::ostream& o) { metrics::writeCsv(t, o); });
  writeFile(jsonPath, "metrics summary", [&](std::ostream& o) { o << summary.dump(2) << '\n'; });

  log << "metrics: " << t.rows.size() << " frame(s) of " << input << "\n"
      << "  table   " << csvPath.string() << "\n"
      << "  summary " << jsonPath.string() << "\n"
      << "  flattening ratio final " << show(summary, "flattening_ratio_final") << ", max "
      << show(summary, "flattening_ratio_max") << "; aspect ratio final "
      << show(summary, "aspect_ratio_final") << "\n"
      << "  splashed " << show(summary, "splashed") << ", fragments " << show(summary, "fragments")
      << ", ejected mass fraction " << show(summary, "ejected_mass_fraction") << "\n"
      << "  solidification time " << show(summary, "solidification_time") << ", front height final "
      << show(summary, "front_height_final") << "\n";
  return 0;
}

}  // namespace splat
