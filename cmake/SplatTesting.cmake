# splat_gtest(target LABEL label SOURCES src... [LIBS lib...] [ENVIRONMENT VAR=VALUE]):
# a GoogleTest executable linked to splat_core (and LIBS) with the project's warnings and
# SPLAT_SOURCE_DIR defined, its tests discovered into CTest under LABEL with one environment
# variable set (gtest_discover_tests flattens a list of them).
function(splat_gtest target)
  cmake_parse_arguments(T "" "LABEL;ENVIRONMENT" "SOURCES;LIBS" ${ARGN})
  add_executable(${target} ${T_SOURCES})
  target_link_libraries(${target} PRIVATE ${T_LIBS} splat_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE SPLAT_SOURCE_DIR="${SPLAT_SOURCE_DIR}")
  splat_warnings(${target})
  set(properties LABELS ${T_LABEL})
  if(DEFINED T_ENVIRONMENT)
    list(APPEND properties ENVIRONMENT ${T_ENVIRONMENT})
  endif()
  # DISCOVERY_TIMEOUT is gtest_discover_tests' own keyword: after PROPERTIES it would end that list
  # (it did, and the physics tests' environment was silently dropped).
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()
