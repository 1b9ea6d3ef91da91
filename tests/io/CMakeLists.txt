add_executable(splat_io_tests FrameWriterTest.cpp)
target_link_libraries(splat_io_tests PRIVATE splat_io VTK::IOXML GTest::gtest GTest::gtest_main)
splat_warnings(splat_io_tests)
gtest_discover_tests(splat_io_tests PROPERTIES LABELS vtk DISCOVERY_TIMEOUT 60)
