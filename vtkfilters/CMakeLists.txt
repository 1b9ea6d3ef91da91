# vtkfilters: splat post-processing (docs/metrics.md).
#   splat_metrics            VTK-free metric algorithms, always built (include root: vtkfilters/,
#                            `#include "metrics/Footprint.h"`).
#   SplatSPH::SplatFilters   VTK module (library SplatFilters) with vtkSplatPhaseFront,
#                            vtkSplatCrossSection, vtkSplatMetrics, vtkSplatFragments; only with
#                            SPLAT_WITH_VTK. The plugin lists it in paraview_add_plugin(MODULES ...).
#   splat_metrics_command    splat::runMetricsCommand() (command/SplatMetricsCommand.h) for
#                            `splatsph metrics`.
add_library(splat_metrics
  metrics/CrossSection.cpp
  metrics/Footprint.cpp
  metrics/FragmentAnalysis.cpp
  metrics/FrontGeometry.cpp
  metrics/MetricsTable.cpp
  metrics/OccupancyGrid.cpp
  metrics/PhaseFractions.cpp
  metrics/SplatMetrics.cpp
  metrics/SubstrateFrame.cpp
)
target_include_directories(splat_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(splat_metrics PUBLIC nlohmann_json::nlohmann_json)
set_target_properties(splat_metrics PROPERTIES POSITION_INDEPENDENT_CODE ON)
splat_warnings(splat_metrics)

if(SPLAT_WITH_VTK)
  find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel
    FiltersCore FiltersPoints ParallelCore ParallelMPI IOXML IOXMLParser)
  vtk_module_scan(
    MODULE_FILES      ${CMAKE_CURRENT_SOURCE_DIR}/SplatFilters/vtk.module
    REQUEST_MODULES   SplatSPH::SplatFilters
    PROVIDES_MODULES  splat_filter_modules
    HIDE_MODULES_FROM_CACHE ON)
  vtk_module_build(
    MODULES             ${splat_filter_modules}
    INSTALL_HEADERS     OFF
    PACKAGE             SplatFilters)

  add_library(splat_metrics_command command/SplatMetricsCommand.cpp)
  target_include_directories(splat_metrics_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/command)
  target_link_libraries(splat_metrics_command
    PUBLIC SplatSPH::SplatFilters
    PRIVATE splat_metrics VTK::IOXML VTK::IOXMLParser VTK::CommonExecutionModel)
  splat_warnings(splat_metrics_command)
endif()

if(SPLAT_BUILD_TESTS)
  add_subdirectory(Testing)
endif()
