#include "vtkSplatFragments.h"

#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include "SplatFrameMetrics.h"
#include "metrics/FragmentAnalysis.h"

vtkStandardNewMacro(vtkSplatFragments);
vtkCxxSetObjectMacro(vtkSplatFragments, Controller, vtkMultiProcessController);

namespace
{
// One-row table on rank 0, the columns only elsewhere (see vtkSplatMetrics).
void AddValue(vtkTable* table, const char* name, double value, bool row)
{
  vtkNew<vtkDoubleArray> column;
  column->SetName(name);
  if (row)
  {
    column->InsertNextValue(value);
  }
  table->AddColumn(column);
}
} // namespace

//------------------------------------------------------------------------------
vtkSplatFragments::vtkSplatFragments()
{
  this->SetNumberOfOutputPorts(2);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkSplatFragments::~vtkSplatFragments()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
int vtkSplatFragments::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

//------------------------------------------------------------------------------
int vtkSplatFragments::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  output->ShallowCopy(input);
  try
  {
    namespace va = splat::vtkadapt;
    const splat::metrics::FrameInfo info = va::readFrameInfo(input, this->Controller);
    const splat::metrics::FrameDroplets local = va::extractDroplets(input, info);
    std::size_t offset = 0;
    const splat::metrics::FrameDroplets all = va::gatherParticles(local, this->Controller, &offset);
    const std::vector<int> labels =
      va::clusterLabels(all, va::linkLengthFor(info, this->LinkLength));
    splat::metrics::FragmentOptions options;
    options.contactHeight = this->ContactHeight;
    options.minFragmentParticles = this->MinFragmentParticles;
    options.splashThreshold = this->SplashThreshold;
    const splat::metrics::FragmentResult r = splat::metrics::analyzeFragments(all, labels, options);

    // Per-particle arrays for this rank's points (droplets in input order, then others -1).
    const std::vector<char> droplet = va::dropletMask(input);
    vtkNew<vtkIntArray> clusterId;
    clusterId->SetName("ClusterId");
    clusterId->SetNumberOfTuples(input->GetNumberOfPoints());
    vtkNew<vtkIntArray> role;
    role->SetName("FragmentRole");
    role->SetNumberOfTuples(input->GetNumberOfPoints());
    std::size_t k = offset;
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      if (!droplet[i])
      {
        clusterId->SetValue(i, -1);
        role->SetValue(i, -1);
        continue;
      }
      const int label = labels[k++];
      const auto& c = r.clusters[static_cast<std::size_t>(label)];
      clusterId->SetValue(i, label);
      role->SetValue(i,
        label == r.mainLabel
          ? 0
          : (c.particles >= static_cast<std::size_t>(options.minFragmentParticles) ? 1 : 2));
    }
    output->GetPointData()->AddArray(clusterId);
    output->GetPointData()->AddArray(role);

    const bool row = !this->Controller || this->Controller->GetLocalProcessId() == 0;
    double mainMass = 0.0;
    for (std::size_t i : r.mainMembers)
    {
      mainMass += all.mass[i];
    }
    AddValue(table, "Time", info.time, row);
    AddValue(table, "Fragments", r.ejecta, row);
    AddValue(table, "EjectedMassFraction", r.ejectedMassFraction, row);
    AddValue(table, "DebrisMassFraction", r.debrisMassFraction, row);
    AddValue(table, "SauterMeanDiameter", r.sauterMeanDiameter, row);
    AddValue(table, "Splashed", r.splashed ? 1.0 : 0.0, row);
    AddValue(table, "Clusters", static_cast<double>(r.clusters.size()), row);
    AddValue(table, "MainSplatParticles", static_cast<double>(r.mainMembers.size()), row);
    AddValue(table, "MainSplatMass", mainMass, row);
    AddValue(table, "MainTouchesSubstrate", r.mainTouchesSubstrate ? 1.0 : 0.0, row);
    AddValue(table, "DropletMass", r.dropletMass, row);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSplatFragments::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LinkLength: " << this->LinkLength << "\n";
  os << indent << "ContactHeight: " << this->ContactHeight << "\n";
  os << indent << "MinFragmentParticles: " << this->MinFragmentParticles << "\n";
  os << indent << "SplashThreshold: " << this->SplashThreshold << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
