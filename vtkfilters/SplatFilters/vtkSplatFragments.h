/**
 * @class   vtkSplatFragments
 * @brief   clusters of droplet particles: main splat, ejecta and the splash verdict
 *
 * The droplet particles (Kind == 0) are clustered with vtkEuclideanClusterExtraction (link
 * length default 1.5 ParticleSpacing). The main splat is the most massive cluster touching the
 * substrate (a particle centre within ContactHeight of it, default ParticleSpacing); the other
 * clusters with at least MinFragmentParticles particles (default 5) are ejecta, smaller ones
 * debris. The frame splashed when the ejecta carry more than SplashThreshold (default 1 %) of
 * the droplet mass (docs/metrics.md, "Fragments and splash").
 *
 * Output 0: the input particles with point arrays ClusterId (-1 for substrate particles) and
 * FragmentRole (-1 substrate, 0 main splat, 1 ejecta, 2 debris).
 * Output 1: a one-row vtkTable: Fragments, EjectedMassFraction, DebrisMassFraction,
 * SauterMeanDiameter (D32 of the ejecta's volume-equivalent diameters), Splashed, Clusters,
 * MainSplatParticles, MainSplatMass, MainTouchesSubstrate, DropletMass.
 *
 * In parallel the droplet particles are gathered on every rank for the clustering, so the
 * answer is the serial one: the table's row is on rank 0 (the other ranks have the columns
 * only), and output 0 keeps each rank's own particles with their global labels.
 *
 * @sa vtkSplatMetrics vtkEuclideanClusterExtraction
 */
#ifndef vtkSplatFragments_h
#define vtkSplatFragments_h

#include "SplatFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;

class SPLATFILTERS_EXPORT vtkSplatFragments : public vtkPolyDataAlgorithm
{
public:
  static vtkSplatFragments* New();
  vtkTypeMacro(vtkSplatFragments, vtkPolyDataAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Link length of the clustering, m (0: 1.5 ParticleSpacing).
  vtkSetClampMacro(LinkLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(LinkLength, double);
  ///@}

  ///@{
  /// Substrate contact height, m (0: ParticleSpacing).
  vtkSetClampMacro(ContactHeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ContactHeight, double);
  ///@}

  ///@{
  /// Smallest detached cluster counted as an ejected fragment (default 5).
  vtkSetClampMacro(MinFragmentParticles, int, 1, VTK_INT_MAX);
  vtkGetMacro(MinFragmentParticles, int);
  ///@}

  ///@{
  /// Ejected mass fraction above which the frame splashed (default 0.01).
  vtkSetClampMacro(SplashThreshold, double, 0.0, 1.0);
  vtkGetMacro(SplashThreshold, double);
  ///@}

  ///@{
  /// Controller for the gathering (default: the global controller).
  void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkSplatFragments();
  ~vtkSplatFragments() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double LinkLength = 0.0;                         // clustering link length (0: derived)
  double ContactHeight = 0.0;                      // substrate contact height (0: derived)
  int MinFragmentParticles = 5;                    // ejecta size limit
  double SplashThreshold = 0.01;                   // ejected mass fraction for a splash
  vtkMultiProcessController* Controller = nullptr; // reductions over ranks

private:
  vtkSplatFragments(const vtkSplatFragments&) = delete;
  void operator=(const vtkSplatFragments&) = delete;
};

#endif
