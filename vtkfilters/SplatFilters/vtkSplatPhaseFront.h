/**
 * @class   vtkSplatPhaseFront
 * @brief   solidification front: the liquid-fraction iso-line (2D) or iso-surface (3D)
 *
 * The droplet particles' LiquidFraction is SPH-interpolated (vtkSPHInterpolator, cubic
 * spline kernel with h = SmoothingLength, volumes m/rho) onto a regular grid of GridSpacing
 * (default ParticleSpacing) covering the droplet, Shepard-normalised, and contoured at
 * LiquidFractionLevel (default 0.5) with vtkContourFilter. The contour is clipped to where
 * the Shepard sum (the kernel's volume coverage) is at least ShepardSumThreshold (default
 * 0.5), so the droplet's free surface produces no front.
 *
 * Output 0: the front (lines in 2D, triangles in 3D) with field data FrontHeightMin,
 * FrontHeightMean, FrontHeightMax: heights of its points above the substrate plane (NaN when
 * there is no front: all liquid or all solid).
 * Output 1: the interpolation grid with LiquidFraction and ShepardSum point arrays.
 *
 * In parallel the unnormalised interpolation sums of every rank are added (AllReduce) before
 * normalising, so the front is the serial one; it is produced on rank 0 only, and the heights
 * on every rank.
 *
 * @warning Needs a frame with Mass, Density, LiquidFraction and Phase (docs/output-format.md).
 * @sa vtkSPHInterpolator vtkContourFilter vtkSplatMetrics
 */
#ifndef vtkSplatPhaseFront_h
#define vtkSplatPhaseFront_h

#include "SplatFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;

class SPLATFILTERS_EXPORT vtkSplatPhaseFront : public vtkPolyDataAlgorithm
{
public:
  static vtkSplatPhaseFront* New();
  vtkTypeMacro(vtkSplatPhaseFront, vtkPolyDataAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Liquid fraction of the front (default 0.5).
  vtkSetClampMacro(LiquidFractionLevel, double, 0.0, 1.0);
  vtkGetMacro(LiquidFractionLevel, double);
  ///@}

  ///@{
  /// Interpolation grid spacing, m (0: ParticleSpacing).
  vtkSetClampMacro(GridSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(GridSpacing, double);
  ///@}

  ///@{
  /// Kernel smoothing length, m (0: the frame's SmoothingLength).
  vtkSetClampMacro(SmoothingLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SmoothingLength, double);
  ///@}

  ///@{
  /// Keep the front where the Shepard sum is at least this (default 0.5).
  vtkSetClampMacro(ShepardSumThreshold, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ShepardSumThreshold, double);
  ///@}

  ///@{
  /// Controller for the reductions (default: the global controller).
  void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkSplatPhaseFront();
  ~vtkSplatPhaseFront() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double LiquidFractionLevel = 0.5;                // iso-value
  double GridSpacing = 0.0;                        // grid spacing (0: derived)
  double SmoothingLength = 0.0;                    // kernel h (0: derived)
  double ShepardSumThreshold = 0.5;                // coverage needed to keep the front
  vtkMultiProcessController* Controller = nullptr; // reductions over ranks

private:
  vtkSplatPhaseFront(const vtkSplatPhaseFront&) = delete;
  void operator=(const vtkSplatPhaseFront&) = delete;
};

#endif
