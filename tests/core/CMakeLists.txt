# Tests of the physics core: unit (kernels, neighbour search, scenes) and physics (validation).
add_executable(splat_core_tests
  KernelTest.cpp
  NeighbourSearchTest.cpp
  SceneTest.cpp
)
target_link_libraries(splat_core_tests PRIVATE splat_core GTest::gtest GTest::gtest_main)
splat_warnings(splat_core_tests)
gtest_discover_tests(splat_core_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
