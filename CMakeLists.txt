cmake_minimum_required(VERSION 3.16)
# C is required: ParaView's VTK links MPI::MPI_C.
project(SplatSPH VERSION 0.1.0 LANGUAGES C CXX)

include(GNUInstallDirs)  # paraview_plugin_build needs CMAKE_INSTALL_INCLUDEDIR
set(BUILD_SHARED_LIBS ON) # the plugin must be a shared library that LoadPlugin can open

option(SPLAT_WITH_VTK "Build the VTK I/O layer, the filters and the ParaView plugin" ON)
option(SPLAT_BUILD_PLUGIN "Build the SplatSPH ParaView plugin (needs SPLAT_WITH_VTK)" ON)
option(SPLAT_WERROR "Treat compiler warnings as errors" OFF)
option(SPLAT_BUILD_TESTS "Build the test suite" ON)
option(SPLAT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer (.ci/run's VTK-free build)" OFF)
option(SPLAT_FUZZ "Build the libFuzzer target of the case parser (needs clang; tests/fuzz)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
if(SPLAT_SANITIZE)
  # Every target, so that a bad access anywhere (core, tests, the libraries they share) is caught;
  # any UB report stops the test (no recovery), so a clean run means none was found.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SPLAT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage feedback from the parser it calls
endif()
include(SplatWarnings)
include(SplatVersion)
include(SplatTesting)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
if(SPLAT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)  # tests/bench (splat_core_bench)
  enable_testing()
  include(GoogleTest)
endif()

if(SPLAT_WITH_VTK)
  find_package(CLI11 REQUIRED)  # the splatsph command line (solver/cli), built only with the VTK I/O layer
  find_package(MPI REQUIRED COMPONENTS C)  # before VTK: ParaView's VTK links MPI::MPI_C
  find_package(ParaView REQUIRED COMPONENTS RemotingServerManager)
  find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML FiltersPoints FiltersCore
    FiltersGeneral FiltersExtraction ParallelCore)
endif()

set(SPLAT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(solver)
add_subdirectory(vtkfilters)  # its VTK-free algorithms build without VTK too
if(SPLAT_WITH_VTK)
  if(SPLAT_BUILD_PLUGIN)
    add_subdirectory(pvplugin)
  endif()
endif()
if(SPLAT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
