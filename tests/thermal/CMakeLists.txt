# Thermal models (issue 4): unit tests of the pair formulas and the phase rule, and physics
# validation against exact solutions (conduction, Stefan, energy budget, Laplace, oscillation).
add_executable(splat_thermal_unit_tests
  EnthalpyRuleTest.cpp
  PairFormulaTest.cpp
)
target_link_libraries(splat_thermal_unit_tests PRIVATE splat_core GTest::gtest GTest::gtest_main)
splat_warnings(splat_thermal_unit_tests)
gtest_discover_tests(splat_thermal_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(splat_thermal_physics_tests
  ConductionTest.cpp
  StefanTest.cpp
  EnergyBudgetTest.cpp
)
target_link_libraries(splat_thermal_physics_tests PRIVATE splat_core GTest::gtest GTest::gtest_main)
target_compile_definitions(splat_thermal_physics_tests PRIVATE SPLAT_SOURCE_DIR="${SPLAT_SOURCE_DIR}")
splat_warnings(splat_thermal_physics_tests)
gtest_discover_tests(splat_thermal_physics_tests PROPERTIES LABELS physics ENVIRONMENT OMP_WAIT_POLICY=PASSIVE DISCOVERY_TIMEOUT 60)

# Surface tension after calibration (uses the calibration procedure of splat_app).
add_executable(splat_surface_physics_tests SurfaceTensionTest.cpp)
target_link_libraries(splat_surface_physics_tests PRIVATE splat_app splat_core GTest::gtest GTest::gtest_main)
target_compile_definitions(splat_surface_physics_tests PRIVATE SPLAT_SOURCE_DIR="${SPLAT_SOURCE_DIR}")
splat_warnings(splat_surface_physics_tests)
gtest_discover_tests(splat_surface_physics_tests PROPERTIES LABELS physics ENVIRONMENT OMP_WAIT_POLICY=PASSIVE DISCOVERY_TIMEOUT 60)
