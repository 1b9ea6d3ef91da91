add_executable(splat_unit_tests
  CaseReaderTest.cpp
  ImpactNumbersTest.cpp
  RunLoopTest.cpp
  SweepPlanTest.cpp
  StudyTest.cpp
  QualityPresetTest.cpp
  RunPlotsTest.cpp
)
target_link_libraries(splat_unit_tests PRIVATE splat_app splat_core GTest::gtest GTest::gtest_main)
target_compile_definitions(splat_unit_tests PRIVATE SPLAT_SOURCE_DIR="${SPLAT_SOURCE_DIR}")
splat_warnings(splat_unit_tests)
gtest_discover_tests(splat_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
