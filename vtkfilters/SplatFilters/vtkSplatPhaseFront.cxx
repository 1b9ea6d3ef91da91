#include "vtkSplatPhaseFront.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "SplatFrameAdaptor.h"

vtkStandardNewMacro(vtkSplatPhaseFront);
vtkCxxSetObjectMacro(vtkSplatPhaseFront, Controller, vtkMultiProcessController);

namespace
{
void AddScalar(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
} // namespace

//------------------------------------------------------------------------------
vtkSplatPhaseFront::vtkSplatPhaseFront()
{
  this->SetNumberOfOutputPorts(2);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkSplatPhaseFront::~vtkSplatPhaseFront()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
int vtkSplatPhaseFront::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkImageData");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

//------------------------------------------------------------------------------
int vtkSplatPhaseFront::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkImageData* gridOut = vtkImageData::GetData(outputVector, 1);
  try
  {
    namespace va = splat::vtkadapt;
    const splat::metrics::FrameInfo info = va::readFrameInfo(input, this->Controller);
    const splat::metrics::FrameDroplets local = va::extractDroplets(input, info);
    va::PhaseFrontOptions options;
    options.level = this->LiquidFractionLevel;
    options.gridSpacing = this->GridSpacing;
    options.smoothingLength = this->SmoothingLength;
    options.shepardThreshold = this->ShepardSumThreshold;
    options.keepGeometry = true;
    const va::PhaseFrontResult r = va::computePhaseFront(local, this->Controller, options);
    vtkSmartPointer<vtkPolyData> front = vtkSmartPointer<vtkPolyData>::Take(r.front);
    vtkSmartPointer<vtkImageData> grid = vtkSmartPointer<vtkImageData>::Take(r.grid);
    const int rank = this->Controller ? this->Controller->GetLocalProcessId() : 0;
    if (rank == 0 && front)
    {
      output->ShallowCopy(front);
    }
    if (rank == 0 && grid)
    {
      gridOut->ShallowCopy(grid);
    }
    AddScalar(output->GetFieldData(), "FrontHeightMin", r.heights.min);
    AddScalar(output->GetFieldData(), "FrontHeightMean", r.heights.mean);
    AddScalar(output->GetFieldData(), "FrontHeightMax", r.heights.max);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSplatPhaseFront::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LiquidFractionLevel: " << this->LiquidFractionLevel << "\n";
  os << indent << "GridSpacing: " << this->GridSpacing << "\n";
  os << indent << "SmoothingLength: " << this->SmoothingLength << "\n";
  os << indent << "ShepardSumThreshold: " << this->ShepardSumThreshold << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
