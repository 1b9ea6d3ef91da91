# Cross-checks of the VTK-free core against VTK (built only with SPLAT_WITH_VTK).
add_executable(splat_vtk_kernel_tests KernelVtkTest.cpp)
target_link_libraries(splat_vtk_kernel_tests PRIVATE splat_core VTK::FiltersPoints VTK::CommonDataModel
  GTest::gtest GTest::gtest_main)
splat_warnings(splat_vtk_kernel_tests)
gtest_discover_tests(splat_vtk_kernel_tests PROPERTIES LABELS vtk DISCOVERY_TIMEOUT 60)
