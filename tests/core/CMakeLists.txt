# Tests of the physics core: unit (kernels, neighbour search, scenes) and physics (validation).
add_executable(splat_core_tests
  KernelTest.cpp
  NeighbourSearchTest.cpp
  SceneTest.cpp
  InstabilityTest.cpp
)
target_link_libraries(splat_core_tests PRIVATE splat_core GTest::gtest GTest::gtest_main)
target_compile_definitions(splat_core_tests PRIVATE SPLAT_SOURCE_DIR="${SPLAT_SOURCE_DIR}")
splat_warnings(splat_core_tests)
gtest_discover_tests(splat_core_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(splat_physics_tests
  DamBreakTest.cpp
  ShearFlowTest.cpp
  HydrostaticTest.cpp
  ConservationTest.cpp
  ImpactWallTest.cpp
  CavitationTest.cpp
)
target_link_libraries(splat_physics_tests PRIVATE splat_core GTest::gtest GTest::gtest_main)
target_compile_definitions(splat_physics_tests PRIVATE SPLAT_SOURCE_DIR="${SPLAT_SOURCE_DIR}")
splat_warnings(splat_physics_tests)
# One thread, passive waiting: the validation scenes are small (0.7k-4k particles), so with two
# threads on a shared 2-core machine (or under ctest -j) barriers dominate: the dam break took 94 s
# instead of 10 s. The threaded paths are exercised by the unit tests (default threads).
gtest_discover_tests(splat_physics_tests PROPERTIES LABELS physics DISCOVERY_TIMEOUT 60
  ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
