# Test suite. Labels: unit, physics, vtk, pvbatch, e2e (ctest -L <label>).
add_subdirectory(unit)
if(SPLAT_WITH_VTK)
  add_subdirectory(io)
  add_subdirectory(e2e)
  add_subdirectory(vtk)
endif()
add_subdirectory(core)
add_subdirectory(thermal)
add_subdirectory(bench)
if(SPLAT_FUZZ)
  add_subdirectory(fuzz)
endif()

# The C++ sources follow the repository's .clang-format files (root: Google, 110 columns;
# vtkfilters/SplatFilters: VTK's style). Registered where clang-format is installed.
find_program(SPLAT_CLANG_FORMAT NAMES clang-format clang-format-14)
find_program(SPLAT_GIT NAMES git)
if(SPLAT_CLANG_FORMAT AND SPLAT_GIT AND EXISTS "${SPLAT_SOURCE_DIR}/.git")
  add_test(NAME Format.SourcesFollowClangFormat
           COMMAND sh -c "'${SPLAT_GIT}' ls-files '*.h' '*.cpp' '*.cxx' | xargs '${SPLAT_CLANG_FORMAT}' --dry-run --Werror"
           WORKING_DIRECTORY "${SPLAT_SOURCE_DIR}")
  set_tests_properties(Format.SourcesFollowClangFormat PROPERTIES LABELS unit)
endif()

# scripts/reproduction_report.py (docs/reproduction.md) on hand-made sweeps; needs the system python with
# matplotlib (scripts/setup.sh installs python3-matplotlib).
if(EXISTS /usr/bin/python3)
  add_test(NAME Reproduction.ReportTablesComeFromTheRuns
           COMMAND /usr/bin/python3 "${SPLAT_SOURCE_DIR}/tests/scripts/test_reproduction_report.py")
  set_tests_properties(Reproduction.ReportTablesComeFromTheRuns PROPERTIES LABELS unit TIMEOUT 120)
  # scripts/accuracy_speed_report.py (docs/accuracy-speed.md) on the committed study.
  add_test(NAME AccuracySpeed.ReportTablesComeFromTheStudy
           COMMAND /usr/bin/python3 "${SPLAT_SOURCE_DIR}/tests/scripts/test_accuracy_speed_report.py")
  set_tests_properties(AccuracySpeed.ReportTablesComeFromTheStudy PROPERTIES LABELS unit TIMEOUT 120)
endif()
