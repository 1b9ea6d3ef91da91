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

if(SPLAT_WITH_VTK)
  add_executable(splat_filters_tests
    MetricsOverTimeTest.cpp
    SplatFiltersTest.cpp
  )
  target_link_libraries(splat_filters_tests PRIVATE SplatSPH::SplatFilters splat_metrics splat_metrics_command
    VTK::CommonDataModel VTK::IOXML ParaView::VTKExtensionsIOCore GTest::gtest GTest::gtest_main)
  splat_warnings(splat_filters_tests)
  gtest_discover_tests(splat_filters_tests PROPERTIES LABELS vtk DISCOVERY_TIMEOUT 60)
endif()

if(SPLAT_WITH_VTK)
  # Distributed: the same frame split across 2 ranks must give the serial answers.
  add_executable(splat_filters_mpi_test SplatFiltersMpiTest.cpp)
  target_link_libraries(splat_filters_mpi_test PRIVATE SplatSPH::SplatFilters splat_metrics
    VTK::CommonDataModel VTK::ParallelMPI GTest::gtest)
  splat_warnings(splat_filters_mpi_test)
  find_program(SPLAT_MPIEXEC NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
  add_test(NAME SplatFiltersMpi.TwoRanksEqualSerial
    COMMAND ${SPLAT_MPIEXEC} --oversubscribe -np 2 $<TARGET_FILE:splat_filters_mpi_test>)
  set_tests_properties(SplatFiltersMpi.TwoRanksEqualSerial PROPERTIES LABELS vtk TIMEOUT 300
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endif()
