#pragma once
// Bridges VTK frames (docs/output-format.md) and the VTK-free metric algorithms: reads the
// frame's field data and arrays, and runs the global reductions over the ranks of a
// vtkMultiProcessController (nullptr or one process: serial). Private to SplatFilters.
#include <stdexcept>
#include <string>
#include <vector>

#include "metrics/FrameDroplets.h"
#include "metrics/FrontGeometry.h"

class vtkDataObject;
class vtkImageData;
class vtkMultiProcessController;
class vtkPointSet;
class vtkPolyData;

namespace splat::vtkadapt
{

/// Thrown for a frame that breaks the contract (missing array, wrong Dimension...).
class FrameError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// The frame's field data (TimeValue, Step, Dimension, ParticleSpacing, ...), agreed across ranks:
/// a rank whose piece has no field data takes the values of the others. Throws FrameError when no
/// rank has ParticleSpacing or when Dimension is not 2 or 3.
metrics::FrameInfo readFrameInfo(vtkDataObject* data, vtkMultiProcessController* controller);

/// The droplet particles (Kind == 0, every particle if Kind is absent) of this rank's piece.
/// Mass, Density, LiquidFraction, Phase and Kind are required (FrameError names the missing one).
metrics::FrameDroplets extractDroplets(vtkPointSet* data, const metrics::FrameInfo& info);

/// Droplet flags of the input points (Kind == 0) in input order; Kind is required (FrameError).
std::vector<char> dropletMask(vtkPointSet* data);

/// Every rank's droplets concatenated in rank order, on every rank; `offset` receives the index
/// of this rank's first particle in the result.
metrics::FrameDroplets gatherParticles(
  const metrics::FrameDroplets& local, vtkMultiProcessController* controller, std::size_t* offset);

/// Cluster labels (0..K-1) by vtkEuclideanClusterExtraction with the given link length.
std::vector<int> clusterLabels(const metrics::FrameDroplets& set, double linkLength);

struct PhaseFrontResult
{
  metrics::HeightStats heights; ///< front height above the substrate
  vtkPolyData* front = nullptr; ///< the iso-line/surface (caller owns; nullptr unless requested)
  vtkImageData* grid = nullptr; ///< the interpolated grid (caller owns; nullptr unless requested)
};

struct PhaseFrontOptions
{
  double level = 0.5;            ///< liquid-fraction iso-value
  double gridSpacing = 0.0;      ///< default: ParticleSpacing
  double smoothingLength = 0.0;  ///< default: SmoothingLength (else 1.3 dx)
  double shepardThreshold = 0.5; ///< keep front where the Shepard sum is at least this
  bool keepGeometry = false;     ///< fill PhaseFrontResult::front and ::grid
};

/// SPH interpolation (vtkSPHInterpolator, cubic kernel) of LiquidFraction onto a grid, summed over
/// the ranks before normalising, then contoured at `level` (vtkContourFilter) and clipped to
/// where the Shepard sum reaches `shepardThreshold` (so the free surface gives no front).
PhaseFrontResult computePhaseFront(const metrics::FrameDroplets& local,
  vtkMultiProcessController* controller, const PhaseFrontOptions& options);

/// Number of processes of the controller (1 for nullptr).
int processCount(vtkMultiProcessController* controller);

} // namespace splat::vtkadapt
