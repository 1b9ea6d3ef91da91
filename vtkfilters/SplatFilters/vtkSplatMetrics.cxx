#include "vtkSplatMetrics.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include "SplatFrameMetrics.h"

vtkStandardNewMacro(vtkSplatMetrics);
vtkCxxSetObjectMacro(vtkSplatMetrics, Controller, vtkMultiProcessController);

struct vtkSplatMetrics::Internals
{
  std::vector<double> TimeSteps;                // input time steps
  std::size_t CurrentIndex = 0;                 // step being computed in the over-time walk
  std::vector<splat::metrics::MetricsRow> Rows; // rows computed so far
};

namespace
{
// The table is global: rank 0 holds the rows, the other ranks the columns only, so that a
// ParaView spreadsheet (which appends the ranks' tables) shows each row once.
void FillTable(vtkTable* table, std::vector<splat::metrics::MetricsRow> rows, int rank)
{
  if (rank != 0)
  {
    rows.clear();
  }
  const std::vector<std::string> names = splat::metrics::metricsColumnNames();
  std::vector<vtkDoubleArray*> columns;
  for (const std::string& name : names)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name.c_str());
    column->SetNumberOfTuples(static_cast<vtkIdType>(rows.size()));
    table->AddColumn(column);
    columns.push_back(column);
  }
  for (std::size_t r = 0; r < rows.size(); ++r)
  {
    const auto values = splat::metrics::metricsColumns(rows[r]);
    for (std::size_t c = 0; c < values.size(); ++c)
    {
      columns[c]->SetValue(static_cast<vtkIdType>(r), values[c].second);
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkSplatMetrics::vtkSplatMetrics()
  : Internal(new Internals)
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkSplatMetrics::~vtkSplatMetrics()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
int vtkSplatMetrics::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkSplatMetrics::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  this->Internal->TimeSteps.clear();
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const int n = inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    const double* steps = inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    this->Internal->TimeSteps.assign(steps, steps + n);
  }
  if (this->OverTime)
  {
    // The table holds every step: it is not itself temporal.
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkSplatMetrics::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (this->OverTime && !this->Internal->TimeSteps.empty())
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(),
      this->Internal->TimeSteps[this->Internal->CurrentIndex]);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkSplatMetrics::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  Internals& state = *this->Internal;

  splat::vtkadapt::FrameMetricsOptions options;
  options.linkLength = this->LinkLength;
  options.metrics.footprint.cellSize = this->FootprintCellSize;
  options.metrics.footprint.closeGaps = this->FootprintCloseGaps;
  options.metrics.fragments.contactHeight = this->ContactHeight;
  options.metrics.fragments.minFragmentParticles = this->MinFragmentParticles;
  options.metrics.fragments.splashThreshold = this->SplashThreshold;
  options.computeFront = this->ComputeFrontHeight;
  options.front.gridSpacing = this->FrontGridSpacing;

  splat::metrics::MetricsRow row;
  try
  {
    // A frame with no field data at all is not a SplatSPH frame but an empty one: the reader found
    // its file missing or unreadable. Say which, rather than "no ParticleSpacing".
    vtkDataSet* ds = vtkDataSet::SafeDownCast(input);
    if (ds && ds->GetNumberOfPoints() == 0 &&
      (!ds->GetFieldData() || ds->GetFieldData()->GetNumberOfArrays() == 0))
    {
      std::ostringstream what;
      what << "the frame";
      if (this->OverTime && !state.TimeSteps.empty())
      {
        what << " at t = " << state.TimeSteps[state.CurrentIndex] << " s (time step "
             << state.CurrentIndex + 1 << " of " << state.TimeSteps.size() << ")";
      }
      else if (input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
      {
        what << " at t = " << input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) << " s";
      }
      what << " is empty: its file is missing or unreadable (the reader names it)";
      throw std::runtime_error(what.str());
    }
    row = splat::vtkadapt::computeFrameMetrics(input, this->Controller, options);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    state.CurrentIndex = 0;
    state.Rows.clear();
    if (request->Has(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING()))
    {
      request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    }
    return 0;
  }
  // The pipeline's time is exact (the .pvd timestep); prefer it to the TimeValue field.
  if (input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    row.time = input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP());
  }

  if (!this->OverTime || state.TimeSteps.empty())
  {
    splat::metrics::setSpreadingSpeed(row, nullptr);
    FillTable(output, { row }, this->Rank());
    return 1;
  }

  if (state.CurrentIndex == 0)
  {
    state.Rows.clear();
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
  }
  splat::metrics::setSpreadingSpeed(row, state.Rows.empty() ? nullptr : &state.Rows.back());
  state.Rows.push_back(row);
  ++state.CurrentIndex;
  if (state.CurrentIndex >= state.TimeSteps.size())
  {
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    FillTable(output, state.Rows, this->Rank());
    state.CurrentIndex = 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkSplatMetrics::Rank() const
{
  return this->Controller ? this->Controller->GetLocalProcessId() : 0;
}

//------------------------------------------------------------------------------
void vtkSplatMetrics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LinkLength: " << this->LinkLength << "\n";
  os << indent << "ContactHeight: " << this->ContactHeight << "\n";
  os << indent << "MinFragmentParticles: " << this->MinFragmentParticles << "\n";
  os << indent << "SplashThreshold: " << this->SplashThreshold << "\n";
  os << indent << "FootprintCellSize: " << this->FootprintCellSize << "\n";
  os << indent << "FootprintCloseGaps: " << this->FootprintCloseGaps << "\n";
  os << indent << "ComputeFrontHeight: " << this->ComputeFrontHeight << "\n";
  os << indent << "FrontGridSpacing: " << this->FrontGridSpacing << "\n";
  os << indent << "OverTime: " << this->OverTime << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
