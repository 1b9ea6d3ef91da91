# Test suite. Labels: unit, physics, vtk, pvbatch, e2e (ctest -L <label>).
add_subdirectory(unit)
if(SPLAT_WITH_VTK)
  add_subdirectory(io)
  add_subdirectory(e2e)
  add_subdirectory(vtk)
endif()
add_subdirectory(core)
add_subdirectory(thermal)
