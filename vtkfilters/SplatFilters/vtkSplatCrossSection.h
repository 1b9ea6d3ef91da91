/**
 * @class   vtkSplatCrossSection
 * @brief   particles in a slab around a vertical section plane and the thickness profile
 *
 * The section plane is X-X' (through the main splat's mass centroid, containing the
 * tangential impact direction and the substrate normal), Y-Y' (through the centroid,
 * perpendicular to X-X'), or a user plane (Origin, Normal; it must not be parallel to the
 * substrate). Seed paper Fig. 7: X-X' is asymmetric after an inclined impact, Y-Y' symmetric.
 *
 * Output 0: the input particles (all kinds, all arrays) with |(x - origin) . n| <= SlabWidth/2
 * (default SlabWidth = SmoothingLength).
 * Output 1: the thickness profile as polylines on the substrate-normal/section-axis plane:
 * points at (position s along the section axis, top surface height), with point arrays
 * Position (s, m) and Thickness (m). The top surface of a bin of BinSize (default
 * ParticleSpacing) is the highest droplet particle centre plus half a particle spacing; a run
 * of empty bins breaks the polyline. Field data: SectionOrigin, SectionNormal, SectionAxis.
 *
 * @sa vtkSplatMetrics vtkSplatFragments
 */
#ifndef vtkSplatCrossSection_h
#define vtkSplatCrossSection_h

#include "SplatFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;

class SPLATFILTERS_EXPORT vtkSplatCrossSection : public vtkPolyDataAlgorithm
{
public:
  static vtkSplatCrossSection* New();
  vtkTypeMacro(vtkSplatCrossSection, vtkPolyDataAlgorithm)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SectionModes
  {
    SECTION_XX = 0,    ///< through the centroid along the tangential impact direction
    SECTION_YY = 1,    ///< through the centroid, perpendicular to X-X'
    SECTION_CUSTOM = 2 ///< Origin and Normal given by the user
  };

  ///@{
  /// Which plane (default SECTION_XX).
  vtkSetClampMacro(SectionMode, int, SECTION_XX, SECTION_CUSTOM);
  vtkGetMacro(SectionMode, int);
  void SetSectionModeToXX() { this->SetSectionMode(SECTION_XX); }
  void SetSectionModeToYY() { this->SetSectionMode(SECTION_YY); }
  void SetSectionModeToCustom() { this->SetSectionMode(SECTION_CUSTOM); }
  ///@}

  ///@{
  /// Plane point and normal for SECTION_CUSTOM.
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  vtkSetVector3Macro(Normal, double);
  vtkGetVector3Macro(Normal, double);
  ///@}

  ///@{
  /// Full width of the slab of particles kept, m (0: SmoothingLength).
  vtkSetClampMacro(SlabWidth, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SlabWidth, double);
  ///@}

  ///@{
  /// Width of the profile bins, m (0: ParticleSpacing).
  vtkSetClampMacro(BinSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(BinSize, double);
  ///@}

  ///@{
  /// Clustering link length for the main splat's centroid, m (0: 1.5 ParticleSpacing).
  vtkSetClampMacro(LinkLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(LinkLength, double);
  ///@}

  ///@{
  /// Substrate contact height for the main splat, m (0: ParticleSpacing).
  vtkSetClampMacro(ContactHeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ContactHeight, double);
  ///@}

  ///@{
  /// Controller for the reductions (default: the global controller).
  void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkSplatCrossSection();
  ~vtkSplatCrossSection() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SectionMode = SECTION_XX;                    // plane choice
  double Origin[3] = { 0.0, 0.0, 0.0 };            // custom plane point
  double Normal[3] = { 0.0, 1.0, 0.0 };            // custom plane normal
  double SlabWidth = 0.0;                          // slab full width (0: derived)
  double BinSize = 0.0;                            // profile bin (0: derived)
  double LinkLength = 0.0;                         // clustering link length (0: derived)
  double ContactHeight = 0.0;                      // substrate contact height (0: derived)
  vtkMultiProcessController* Controller = nullptr; // reductions over ranks

private:
  vtkSplatCrossSection(const vtkSplatCrossSection&) = delete;
  void operator=(const vtkSplatCrossSection&) = delete;
};

#endif
