# splatsph: the command line (needs the VTK I/O layer).
add_executable(splatsph main.cpp RunCommand.cpp CheckCommand.cpp VtpFrameSink.cpp MetricsCommand.cpp
  RenderCommand.cpp BenchCommand.cpp CalibrateCommand.cpp SweepCommand.cpp SweepRunner.cpp StudyCommand.cpp CompareCommand.cpp
  SharedScripts.cpp)
target_link_libraries(splatsph PRIVATE splat_app splat_io splat_core CLI11::CLI11 splat_metrics_command
  nlohmann_json::nlohmann_json)
splat_warnings(splatsph)
