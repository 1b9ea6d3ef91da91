/**
 * @class   vtkSplatMetrics
 * @brief   one-row table of splat metrics, or the same metrics against time
 *
 * vtkSplatMetrics reads a SplatSPH frame (docs/output-format.md) and produces a vtkTable with
 * the effective diameter D, the flattening ratio xi = D/d (Eq. 19 of the seed paper), major
 * and minor axes and aspect ratio from the footprint's second moments, maximum and mean
 * thickness, footprint area, centroid, solid/mushy/liquid mass fractions, phase-front height
 * (vtkSplatPhaseFront), spreading speed, and the fragment statistics of vtkSplatFragments.
 * Definitions: docs/metrics.md. Every parameter defaults (value 0) to one derived from the
 * frame's field data (ParticleSpacing dx, SmoothingLength h).
 *
 * With OverTime on, the filter walks every time step of its input (as
 * vtkExtractDataArraysOverTime does: UPDATE_TIME_STEP + CONTINUE_EXECUTING) and returns one
 * row per step; SpreadingSpeed is then dD/dt between consecutive rows (NaN otherwise).
 *
 * In parallel (vtkMultiProcessController with several processes, default the global one) the
 * particles are gathered for the clustering and the phase front is reduced over the ranks, so
 * the answer is the serial one; rank 0 holds the rows, the other ranks an empty table with the
 * same columns (a ParaView spreadsheet appends the ranks' tables).
 *
 * @warning 2D frames: D is the footprint length; MinorAxis and AspectRatio are NaN.
 * @sa vtkSplatFragments vtkSplatPhaseFront vtkSplatCrossSection vtkExtractDataArraysOverTime
 */
#ifndef vtkSplatMetrics_h
#define vtkSplatMetrics_h

#include "SplatFiltersModule.h" // for export macro
#include "vtkTableAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkMultiProcessController;

class SPLATFILTERS_EXPORT vtkSplatMetrics : public vtkTableAlgorithm
{
public:
  static vtkSplatMetrics* New();
  vtkTypeMacro(vtkSplatMetrics, vtkTableAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Link length of the droplet clustering, m (0: 1.5 ParticleSpacing).
  vtkSetClampMacro(LinkLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(LinkLength, double);
  ///@}

  ///@{
  /// A cluster touches the substrate if a particle centre is this close to it, m (0:
  /// ParticleSpacing).
  vtkSetClampMacro(ContactHeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ContactHeight, double);
  ///@}

  ///@{
  /// Detached clusters with fewer particles are debris, not ejecta (default 5).
  vtkSetClampMacro(MinFragmentParticles, int, 1, VTK_INT_MAX);
  vtkGetMacro(MinFragmentParticles, int);
  ///@}

  ///@{
  /// Splash if the ejected mass fraction exceeds this (default 0.01).
  vtkSetClampMacro(SplashThreshold, double, 0.0, 1.0);
  vtkGetMacro(SplashThreshold, double);
  ///@}

  ///@{
  /// Footprint grid cell, m (0: ParticleSpacing).
  vtkSetClampMacro(FootprintCellSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(FootprintCellSize, double);
  ///@}

  ///@{
  /// Close one-cell gaps and fill holes of the footprint grid (default on).
  vtkSetMacro(FootprintCloseGaps, bool);
  vtkGetMacro(FootprintCloseGaps, bool);
  vtkBooleanMacro(FootprintCloseGaps, bool);
  ///@}

  ///@{
  /// Compute the phase-front height (SPH interpolation + contour; default on).
  vtkSetMacro(ComputeFrontHeight, bool);
  vtkGetMacro(ComputeFrontHeight, bool);
  vtkBooleanMacro(ComputeFrontHeight, bool);
  ///@}

  ///@{
  /// Phase-front interpolation grid spacing, m (0: ParticleSpacing).
  vtkSetClampMacro(FrontGridSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(FrontGridSpacing, double);
  ///@}

  ///@{
  /// Walk all time steps and return one row per step (default off: one row).
  vtkSetMacro(OverTime, bool);
  vtkGetMacro(OverTime, bool);
  vtkBooleanMacro(OverTime, bool);
  ///@}

  ///@{
  /// Controller for the global reductions (default: the global controller).
  void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkSplatMetrics();
  ~vtkSplatMetrics() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double LinkLength = 0.0;                         // clustering link length (0: derived)
  double ContactHeight = 0.0;                      // substrate contact height (0: derived)
  int MinFragmentParticles = 5;                    // ejecta size limit
  double SplashThreshold = 0.01;                   // ejected mass fraction for a splash
  double FootprintCellSize = 0.0;                  // footprint grid cell (0: derived)
  bool FootprintCloseGaps = true;                  // closing + hole filling of the footprint
  bool ComputeFrontHeight = true;                  // run the phase front
  double FrontGridSpacing = 0.0;                   // phase-front grid (0: derived)
  bool OverTime = false;                           // one row per time step
  vtkMultiProcessController* Controller = nullptr; // reductions over ranks

private:
  vtkSplatMetrics(const vtkSplatMetrics&) = delete;
  void operator=(const vtkSplatMetrics&) = delete;

  int Rank() const; // this process's rank in Controller (0 without one)

  struct Internals;
  std::unique_ptr<Internals> Internal; // time steps and rows of the over-time walk
};

#endif
