# splat_core: the VTK-free physics core (C++17, Eigen, OpenMP).
add_library(splat_core
  common/AtomicFile.cpp
  common/StateArchive.cpp
  case/CaseSchema.cpp
  case/CaseReader.cpp
  case/CaseValidation.cpp
  case/ImpactNumbers.cpp
  case/ModelPreset.cpp
  case/QualityPreset.cpp
  scene/SceneBuilder.cpp
  physics/ModelFactory.cpp
  physics/surface/CalibrationFile.cpp
  sim/MakeSimulation.cpp
  sim/SphSolver2D.cpp
  sim/SphSolver3D.cpp
)
target_include_directories(splat_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(splat_core
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE tomlplusplus::tomlplusplus)
splat_warnings(splat_core)
