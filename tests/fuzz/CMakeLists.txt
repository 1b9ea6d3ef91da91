# The case parser's libFuzzer target (SPLAT_FUZZ=ON, clang only). .ci/run builds it in its own tree
# and runs it from the seed corpus for a bounded time.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SPLAT_FUZZ needs clang (-fsanitize=fuzzer): configure with CMAKE_CXX_COMPILER=clang++")
endif()
add_executable(splat_case_fuzz CaseParserFuzz.cpp)
target_compile_options(splat_case_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(splat_case_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(splat_case_fuzz PRIVATE splat_core)
target_compile_definitions(splat_case_fuzz PRIVATE SPLAT_SOURCE_DIR="${SPLAT_SOURCE_DIR}")
splat_warnings(splat_case_fuzz)

# The checkpoint reader (common/StateArchive.h), seeded with a small state written by the test below.
add_executable(splat_state_fuzz StateFileFuzz.cpp)
target_compile_options(splat_state_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(splat_state_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(splat_state_fuzz PRIVATE splat_core)
splat_warnings(splat_state_fuzz)
