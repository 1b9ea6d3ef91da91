#include "SplatFrameAdaptor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkEuclideanClusterExtraction.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "metrics/SubstrateFrame.h"

namespace splat::vtkadapt
{
namespace
{

using metrics::FrameDroplets;
using metrics::FrameInfo;

bool parallel(vtkMultiProcessController* c)
{
  return c && c->GetNumberOfProcesses() > 1;
}

// Field-data value and presence flag; absent -> -inf so that MAX over ranks picks a present one.
void fieldValues(vtkFieldData* fd, const char* name, int components, double* out)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  for (int k = 0; k < components; ++k)
    out[k] = (a && a->GetNumberOfTuples() > 0 && a->GetNumberOfComponents() >= components)
      ? a->GetComponent(0, k)
      : -std::numeric_limits<double>::infinity();
}

vtkDataArray* requiredArray(vtkPointSet* data, const char* name)
{
  vtkDataArray* a = data->GetPointData()->GetArray(name);
  if (!a)
    throw FrameError(
      std::string("frame has no point array '") + name + "' (docs/output-format.md)");
  if (a->GetNumberOfTuples() != data->GetNumberOfPoints())
    throw FrameError(std::string("point array '") + name + "' has the wrong number of tuples");
  return a;
}

template <typename T>
std::vector<T> gatherv(vtkMultiProcessController* c, const std::vector<T>& local, int width,
  const std::vector<vtkIdType>& counts)
{
  const int n = c->GetNumberOfProcesses();
  std::vector<vtkIdType> lengths(n), offsets(n);
  vtkIdType total = 0;
  for (int r = 0; r < n; ++r)
  {
    lengths[r] = counts[r] * width;
    offsets[r] = total;
    total += lengths[r];
  }
  std::vector<T> out(static_cast<std::size_t>(std::max<vtkIdType>(total, 1)));
  T dummy{};
  c->AllGatherV(local.empty() ? &dummy : local.data(), out.data(),
    static_cast<vtkIdType>(local.size()), lengths.data(), offsets.data());
  out.resize(static_cast<std::size_t>(total));
  return out;
}

} // namespace

int processCount(vtkMultiProcessController* controller)
{
  return controller ? controller->GetNumberOfProcesses() : 1;
}

FrameInfo readFrameInfo(vtkDataObject* data, vtkMultiProcessController* controller)
{
  vtkFieldData* fd = data ? data->GetFieldData() : nullptr;
  // Layout: TimeValue Step Dimension ParticleSpacing SmoothingLength DropletDiameter ImpactAngle
  //         SubstrateOrigin(3) SubstrateNormal(3)
  double v[13];
  fieldValues(fd, "TimeValue", 1, v + 0);
  fieldValues(fd, "Step", 1, v + 1);
  fieldValues(fd, "Dimension", 1, v + 2);
  fieldValues(fd, "ParticleSpacing", 1, v + 3);
  fieldValues(fd, "SmoothingLength", 1, v + 4);
  fieldValues(fd, "DropletDiameter", 1, v + 5);
  fieldValues(fd, "ImpactAngle", 1, v + 6);
  fieldValues(fd, "SubstrateOrigin", 3, v + 7);
  fieldValues(fd, "SubstrateNormal", 3, v + 10);
  if (parallel(controller))
  {
    double g[13];
    controller->AllReduce(v, g, 13, vtkCommunicator::MAX_OP);
    std::copy(g, g + 13, v);
  }
  auto present = [](double x) { return std::isfinite(x); };
  FrameInfo info;
  if (!present(v[3]) || !(v[3] > 0.0))
    throw FrameError("frame field data has no positive 'ParticleSpacing' (docs/output-format.md)");
  info.spacing = v[3];
  if (present(v[2]))
  {
    info.dimension = static_cast<int>(std::lround(v[2]));
    if (info.dimension != 2 && info.dimension != 3)
      throw FrameError(
        "frame field data 'Dimension' = " + std::to_string(v[2]) + " (allowed: 2 or 3)");
  }
  if (present(v[0]))
    info.time = v[0];
  if (present(v[1]))
    info.step = std::lround(v[1]);
  info.smoothingLength = present(v[4]) && v[4] > 0.0 ? v[4] : 1.3 * info.spacing;
  if (present(v[5]))
    info.dropletDiameter = v[5];
  if (present(v[6]))
    info.impactAngleDeg = v[6];
  if (present(v[7]))
    info.substrateOrigin = { v[7], v[8], v[9] };
  if (present(v[10]))
    info.substrateNormal = { v[10], v[11], v[12] };
  return info;
}

std::vector<char> dropletMask(vtkPointSet* data)
{
  const vtkIdType n = data->GetNumberOfPoints();
  std::vector<char> mask(static_cast<std::size_t>(n), 1);
  if (n == 0)
    return mask;
  // Required: without it substrate particles would be counted as droplet (a flat "splat" of the
  // substrate's width).
  const auto range = vtk::DataArrayValueRange<1>(requiredArray(data, "Kind"));
  for (vtkIdType i = 0; i < n; ++i)
    mask[i] = range[i] == 0 ? 1 : 0;
  return mask;
}

FrameDroplets extractDroplets(vtkPointSet* data, const FrameInfo& info)
{
  FrameDroplets set;
  set.info = info;
  if (!data || data->GetNumberOfPoints() == 0)
    return set;
  const auto mass = vtk::DataArrayValueRange<1>(requiredArray(data, "Mass"));
  const auto rho = vtk::DataArrayValueRange<1>(requiredArray(data, "Density"));
  const auto lf = vtk::DataArrayValueRange<1>(requiredArray(data, "LiquidFraction"));
  const auto phase = vtk::DataArrayValueRange<1>(requiredArray(data, "Phase"));
  const std::vector<char> droplet = dropletMask(data);
  vtkDataArray* ejected = data->GetPointData()->GetArray("Ejected"); // optional (phase model runs)
  set.ejectedKnown = ejected != nullptr;
  vtkPoints* pts = data->GetPoints();
  double x[3];
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    if (!droplet[i])
      continue;
    pts->GetPoint(i, x);
    set.add({ x[0], x[1], x[2] }, mass[i], rho[i], lf[i], static_cast<int>(std::lround(phase[i])),
      ejected && ejected->GetComponent(i, 0) > 0.5 ? 1 : 0);
  }
  return set;
}

FrameDroplets gatherParticles(
  const FrameDroplets& local, vtkMultiProcessController* controller, std::size_t* offset)
{
  if (offset)
    *offset = 0;
  if (!parallel(controller))
    return local;
  const int n = controller->GetNumberOfProcesses();
  const vtkIdType mine = static_cast<vtkIdType>(local.size());
  std::vector<vtkIdType> counts(n);
  controller->AllGather(&mine, counts.data(), 1);
  if (offset)
    for (int r = 0; r < controller->GetLocalProcessId(); ++r)
      *offset += static_cast<std::size_t>(counts[r]);
  FrameDroplets all;
  all.info = local.info;
  all.position = gatherv(controller, local.position, 3, counts);
  all.mass = gatherv(controller, local.mass, 1, counts);
  all.density = gatherv(controller, local.density, 1, counts);
  all.liquidFraction = gatherv(controller, local.liquidFraction, 1, counts);
  all.phase = gatherv(controller, local.phase, 1, counts);
  all.ejected = gatherv(controller, local.ejected, 1, counts);
  all.ejectedKnown = local.ejectedKnown;
  return all;
}

std::vector<int> clusterLabels(const FrameDroplets& set, double linkLength)
{
  std::vector<int> labels(set.size(), 0);
  if (set.size() == 0)
    return labels;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(set.size()));
  vtkNew<vtkIdTypeArray> index;
  index->SetName("SplatIndex");
  index->SetNumberOfTuples(static_cast<vtkIdType>(set.size()));
  for (std::size_t i = 0; i < set.size(); ++i)
  {
    pts->SetPoint(static_cast<vtkIdType>(i), set.point(i));
    index->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(i));
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(pts);
  cloud->GetPointData()->AddArray(index);
  vtkNew<vtkEuclideanClusterExtraction> clusters;
  clusters->SetInputData(cloud);
  clusters->SetRadius(linkLength);
  clusters->SetExtractionModeToAllClusters();
  clusters->ColorClustersOn();
  clusters->Update();
  vtkPointSet* out = vtkPointSet::SafeDownCast(clusters->GetOutput());
  vtkDataArray* id = out->GetPointData()->GetArray("ClusterId");
  vtkDataArray* back = out->GetPointData()->GetArray("SplatIndex");
  if (!id || !back || out->GetNumberOfPoints() != static_cast<vtkIdType>(set.size()))
    throw FrameError("cluster extraction lost particles");
  for (vtkIdType k = 0; k < out->GetNumberOfPoints(); ++k)
    labels[static_cast<std::size_t>(back->GetTuple1(k))] = static_cast<int>(id->GetTuple1(k));
  return labels;
}

} // namespace splat::vtkadapt
