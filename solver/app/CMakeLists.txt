# splat_app: the VTK-free application layer (run loop, output folder, check report).
configure_file(SplatVersion.h.in ${CMAKE_CURRENT_BINARY_DIR}/SplatVersion.h @ONLY)
add_library(splat_app RunLoop.cpp Checkpoint.cpp SweepPlan.cpp StudyPlan.cpp StudyAnalysis.cpp RunPlots.cpp RunFolder.cpp CheckReport.cpp CaseWarnings.cpp FrameCheck.cpp Calibration.cpp
  Benchmark.cpp)
target_include_directories(splat_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(splat_app PUBLIC splat_core PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(splat_app PRIVATE SPLAT_SOURCE_DIR="${SPLAT_SOURCE_DIR}")
splat_warnings(splat_app)
