set(classes
  vtkSplatCrossSection
  vtkSplatFragments
  vtkSplatMetrics
  vtkSplatPhaseFront
)
set(private_headers
  SplatFrameAdaptor.h
  SplatFrameMetrics.h
)
set(sources
  SplatFrameAdaptor.cxx
  SplatFrameMetrics.cxx
  SplatPhaseFrontCompute.cxx
)
vtk_module_add_module(SplatSPH::SplatFilters
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_HEADERS ${private_headers})
# Private to the module: the VTK-free algorithms.
vtk_module_link(SplatSPH::SplatFilters PRIVATE splat_metrics)
splat_warnings(SplatFilters)
