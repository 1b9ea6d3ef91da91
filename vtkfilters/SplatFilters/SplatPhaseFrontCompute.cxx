// computePhaseFront: SPH interpolation summed over the ranks, contour, Shepard clip.
#include "SplatFrameAdaptor.h"

#include <algorithm>
#include <limits>

#include "vtkClipPolyData.h"
#include "vtkCommunicator.h"
#include "vtkContourFilter.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProbeFilter.h"
#include "vtkSPHCubicKernel.h"
#include "vtkSPHInterpolator.h"

#include "metrics/SubstrateFrame.h"

namespace splat::vtkadapt
{
namespace
{

using metrics::FrameDroplets;

vtkNew<vtkDoubleArray> doubleArray(const char* name, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), vtk::DataArrayValueRange<1>(a.Get()).begin());
  return a;
}

// Global bounds of the droplet particles; false when no rank has a particle.
bool globalBounds(
  const FrameDroplets& local, vtkMultiProcessController* c, std::array<double, 6>& b)
{
  // min of (x, y, z, -x, -y, -z)
  double m[6];
  std::fill(m, m + 6, std::numeric_limits<double>::max());
  for (std::size_t i = 0; i < local.size(); ++i)
    for (int k = 0; k < 3; ++k)
    {
      m[k] = std::min(m[k], local.point(i)[k]);
      m[k + 3] = std::min(m[k + 3], -local.point(i)[k]);
    }
  if (c && c->GetNumberOfProcesses() > 1)
  {
    double g[6];
    c->AllReduce(m, g, 6, vtkCommunicator::MIN_OP);
    std::copy(g, g + 6, m);
  }
  if (m[0] > m[3] * -1.0)
    return false;
  b = { m[0], -m[3], m[1], -m[4], m[2], -m[5] };
  return true;
}

// Unnormalised sums sum(V W f) and sum(V W) of this rank's particles on the grid points.
void localSums(const FrameDroplets& local, vtkImageData* grid, double h, int dimension,
  std::vector<double>& weighted, std::vector<double>& shepard)
{
  const auto n = static_cast<std::size_t>(grid->GetNumberOfPoints());
  weighted.assign(n, 0.0);
  shepard.assign(n, 0.0);
  if (local.size() == 0)
    return;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(local.size()));
  for (std::size_t i = 0; i < local.size(); ++i)
    pts->SetPoint(static_cast<vtkIdType>(i), local.point(i));
  vtkNew<vtkPolyData> source;
  source->SetPoints(pts);
  source->GetPointData()->AddArray(doubleArray("LiquidFraction", local.liquidFraction));
  source->GetPointData()->AddArray(doubleArray("Mass", local.mass));
  source->GetPointData()->AddArray(doubleArray("Density", local.density));

  vtkNew<vtkSPHCubicKernel> kernel;
  kernel->SetDimension(dimension);
  kernel->SetSpatialStep(h);
  vtkNew<vtkSPHInterpolator> sph;
  sph->SetInputData(grid);
  sph->SetSourceData(source);
  sph->SetKernel(kernel);
  sph->SetMassArrayName("Mass");
  sph->SetDensityArrayName("Density");
  sph->AddExcludedArray("Mass");
  sph->AddExcludedArray("Density");
  sph->ShepardNormalizationOff(); // normalised after the sums over the ranks
  sph->ComputeShepardSumOn();
  sph->SetShepardSumArrayName("ShepardSum");
  sph->SetNullPointsStrategyToNullValue();
  sph->SetNullValue(0.0);
  sph->PassPointArraysOff();
  sph->PassCellArraysOff();
  sph->PassFieldArraysOff();
  sph->Update();
  vtkPointData* pd = sph->GetOutput()->GetPointData();
  vtkDataArray* f = pd->GetArray("LiquidFraction");
  vtkDataArray* w = pd->GetArray("ShepardSum");
  if (!f || !w)
    throw FrameError("SPH interpolation produced no LiquidFraction/ShepardSum");
  const auto fr = vtk::DataArrayValueRange<1>(f);
  const auto wr = vtk::DataArrayValueRange<1>(w);
  std::copy(fr.begin(), fr.end(), weighted.begin());
  std::copy(wr.begin(), wr.end(), shepard.begin());
}

} // namespace

PhaseFrontResult computePhaseFront(const FrameDroplets& local,
  vtkMultiProcessController* controller, const PhaseFrontOptions& options)
{
  PhaseFrontResult result;
  result.heights = metrics::heightStats({});
  std::array<double, 6> bounds{};
  if (!globalBounds(local, controller, bounds))
    return result;
  const double cell = options.gridSpacing > 0.0 ? options.gridSpacing : local.info.spacing;
  const double h =
    options.smoothingLength > 0.0 ? options.smoothingLength : local.info.smoothingLength;
  const metrics::FrontGrid fg = metrics::frontGridFor(bounds, cell, local.info.dimension);

  vtkNew<vtkImageData> grid;
  grid->SetOrigin(fg.origin.data());
  grid->SetSpacing(fg.spacing.data());
  grid->SetDimensions(fg.dims.data());

  std::vector<double> weighted, shepard;
  localSums(local, grid, h, local.info.dimension, weighted, shepard);
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    std::vector<double> sum(weighted.size());
    controller->AllReduce(
      weighted.data(), sum.data(), static_cast<vtkIdType>(sum.size()), vtkCommunicator::SUM_OP);
    weighted.swap(sum);
    sum.assign(shepard.size(), 0.0);
    controller->AllReduce(
      shepard.data(), sum.data(), static_cast<vtkIdType>(sum.size()), vtkCommunicator::SUM_OP);
    shepard.swap(sum);
  }
  grid->GetPointData()->AddArray(doubleArray("ShepardSum", shepard));
  grid->GetPointData()->AddArray(
    doubleArray("LiquidFraction", metrics::shepardNormalize(weighted, shepard)));
  grid->GetPointData()->SetActiveScalars("LiquidFraction");

  vtkNew<vtkContourFilter> contour;
  contour->SetInputData(grid);
  contour->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "LiquidFraction");
  contour->SetValue(0, options.level);
  contour->ComputeScalarsOn();
  contour->Update();
  // The 2D contour does not carry the other arrays: probe the Shepard sum at the front points.
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputConnection(contour->GetOutputPort());
  probe->SetSourceData(grid);
  probe->Update();
  vtkNew<vtkPolyData> iso;
  iso->ShallowCopy(probe->GetOutput());
  if (iso->GetNumberOfPoints() > 0 && !iso->GetPointData()->GetArray("ShepardSum"))
    throw FrameError("phase front: probing the Shepard sum failed");
  iso->GetPointData()->SetActiveScalars("ShepardSum");
  vtkNew<vtkClipPolyData> clip; // keep the front inside the fluid, drop the free surface
  clip->SetInputData(iso);
  clip->SetValue(options.shepardThreshold);
  clip->Update();
  vtkPolyData* front = clip->GetOutput();

  const metrics::SubstrateFrame frame(local.info);
  std::vector<double> heights(static_cast<std::size_t>(front->GetNumberOfPoints()));
  double x[3];
  for (vtkIdType i = 0; i < front->GetNumberOfPoints(); ++i)
  {
    front->GetPoint(i, x);
    heights[static_cast<std::size_t>(i)] = frame.height(x);
  }
  result.heights = metrics::heightStats(heights);
  if (options.keepGeometry)
  {
    result.front = vtkPolyData::New();
    result.front->ShallowCopy(front);
    result.front->GetPointData()->SetActiveScalars("LiquidFraction");
    result.grid = vtkImageData::New();
    result.grid->ShallowCopy(grid);
  }
  return result;
}

} // namespace splat::vtkadapt
