# Tests of the splat metrics. Labels: unit (VTK-free algorithms), vtk (the SplatFilters module,
# the metrics command and the MPI run under mpirun -np 2).
add_executable(splat_metrics_tests
  CrossSectionTest.cpp
  FootprintTest.cpp
  FragmentAnalysisTest.cpp
  MetricsTableTest.cpp
)
target_link_libraries(splat_metrics_tests PRIVATE splat_metrics GTest::gtest GTest::gtest_main)
splat_warnings(splat_metrics_tests)
gtest_discover_tests(splat_metrics_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
