# splat_io: the solver's VTK I/O layer (frames and the .pvd index).
add_library(splat_io FrameWriter.cpp PvdIndex.cpp)
target_include_directories(splat_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(splat_io PUBLIC splat_core VTK::CommonCore VTK::CommonDataModel PRIVATE VTK::IOXML)
splat_warnings(splat_io)
