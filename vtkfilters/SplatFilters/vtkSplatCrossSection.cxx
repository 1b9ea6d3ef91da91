#include "vtkSplatCrossSection.h"

#include <cmath>

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "SplatFrameMetrics.h"
#include "metrics/CrossSection.h"

vtkStandardNewMacro(vtkSplatCrossSection);
vtkCxxSetObjectMacro(vtkSplatCrossSection, Controller, vtkMultiProcessController);

namespace
{
void AddVector(vtkFieldData* fd, const char* name, const splat::metrics::Vec3& v)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->InsertNextTuple(v.data());
  fd->AddArray(a);
}

// Output 1: polylines through the profile samples, broken where bins are empty.
void BuildProfile(vtkPolyData* out, const splat::metrics::SectionProfile& profile,
  const splat::metrics::SubstrateFrame& frame, double bin)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> position;
  position->SetName("Position");
  vtkNew<vtkDoubleArray> thickness;
  thickness->SetName("Thickness");
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdList> run;
  auto flush = [&]()
  {
    if (run->GetNumberOfIds() > 0)
    {
      lines->InsertNextCell(run);
    }
    run->Reset();
  };
  for (std::size_t k = 0; k < profile.samples.size(); ++k)
  {
    const auto& s = profile.samples[k];
    if (k > 0 && s.position - profile.samples[k - 1].position > 1.5 * bin)
    {
      flush();
    }
    double x[3];
    for (int c = 0; c < 3; ++c)
    {
      x[c] = profile.foot[c] + s.position * profile.axis[c] + s.thickness * frame.normal()[c];
    }
    run->InsertNextId(pts->InsertNextPoint(x));
    position->InsertNextValue(s.position);
    thickness->InsertNextValue(s.thickness);
  }
  flush();
  out->SetPoints(pts);
  out->SetLines(lines);
  out->GetPointData()->AddArray(position);
  out->GetPointData()->AddArray(thickness);
  out->GetPointData()->SetActiveScalars("Thickness");
}
} // namespace

//------------------------------------------------------------------------------
vtkSplatCrossSection::vtkSplatCrossSection()
{
  this->SetNumberOfOutputPorts(2);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkSplatCrossSection::~vtkSplatCrossSection()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
int vtkSplatCrossSection::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* slab = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* profileOut = vtkPolyData::GetData(outputVector, 1);
  try
  {
    namespace va = splat::vtkadapt;
    namespace sm = splat::metrics;
    const sm::FrameInfo info = va::readFrameInfo(input, this->Controller);
    const sm::FrameDroplets local = va::extractDroplets(input, info);
    const sm::FrameDroplets all = va::gatherParticles(local, this->Controller, nullptr);
    const sm::SubstrateFrame frame(info);

    sm::SectionPlane plane{ { this->Origin[0], this->Origin[1], this->Origin[2] },
      { this->Normal[0], this->Normal[1], this->Normal[2] } };
    if (this->SectionMode != SECTION_CUSTOM)
    {
      const std::vector<int> labels =
        va::clusterLabels(all, va::linkLengthFor(info, this->LinkLength));
      sm::FragmentOptions options;
      options.contactHeight = this->ContactHeight;
      const sm::FragmentResult r = sm::analyzeFragments(all, labels, options);
      sm::Vec3 c{ 0.0, 0.0, 0.0 };
      double m = 0.0;
      for (std::size_t i : r.mainMembers)
      {
        m += all.mass[i];
        for (int k = 0; k < 3; ++k)
        {
          c[k] += all.mass[i] * all.point(i)[k];
        }
      }
      if (m > 0.0)
      {
        for (double& x : c)
        {
          x /= m;
        }
      }
      plane = this->SectionMode == SECTION_XX ? sm::sectionXX(frame, c) : sm::sectionYY(frame, c);
    }
    const double width = this->SlabWidth > 0.0 ? this->SlabWidth : info.smoothingLength;
    const double bin = this->BinSize > 0.0 ? this->BinSize : info.spacing;
    const sm::SectionProfile profile = sm::computeSection(all, plane, 0.5 * width, bin);

    // Output 0: this rank's particles of every kind inside the slab.
    const sm::Vec3 n = sm::normalized(plane.normal);
    vtkNew<vtkIdList> keep;
    double x[3];
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      input->GetPoint(i, x);
      const double d = (x[0] - plane.origin[0]) * n[0] + (x[1] - plane.origin[1]) * n[1] +
        (x[2] - plane.origin[2]) * n[2];
      if (std::abs(d) <= 0.5 * width)
      {
        keep->InsertNextId(i);
      }
    }
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    input->GetPoints()->GetPoints(keep, pts);
    vtkNew<vtkCellArray> verts;
    for (vtkIdType k = 0; k < keep->GetNumberOfIds(); ++k)
    {
      verts->InsertNextCell(1, &k);
    }
    slab->SetPoints(pts);
    slab->SetVerts(verts);
    slab->GetPointData()->CopyAllocate(input->GetPointData(), keep->GetNumberOfIds());
    for (vtkIdType k = 0; k < keep->GetNumberOfIds(); ++k)
    {
      slab->GetPointData()->CopyData(input->GetPointData(), keep->GetId(k), k);
    }
    slab->GetFieldData()->ShallowCopy(input->GetFieldData());

    const int rank = this->Controller ? this->Controller->GetLocalProcessId() : 0;
    if (rank == 0) // the profile is global: one copy
    {
      BuildProfile(profileOut, profile, frame, bin);
    }
    for (vtkPolyData* out : { slab, profileOut })
    {
      AddVector(out->GetFieldData(), "SectionOrigin", plane.origin);
      AddVector(out->GetFieldData(), "SectionNormal", n);
      AddVector(out->GetFieldData(), "SectionAxis", profile.axis);
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSplatCrossSection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SectionMode: " << this->SectionMode << "\n";
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2]
     << "\n";
  os << indent << "Normal: " << this->Normal[0] << " " << this->Normal[1] << " " << this->Normal[2]
     << "\n";
  os << indent << "SlabWidth: " << this->SlabWidth << "\n";
  os << indent << "BinSize: " << this->BinSize << "\n";
  os << indent << "LinkLength: " << this->LinkLength << "\n";
  os << indent << "ContactHeight: " << this->ContactHeight << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
