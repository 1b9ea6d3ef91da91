# Records the git revision for `splatsph --version` (at configure time).
find_package(Git QUIET)
set(SPLAT_GIT_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=10
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    OUTPUT_VARIABLE _rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _res)
  if(_res EQUAL 0 AND _rev)
    set(SPLAT_GIT_REVISION ${_rev})
  endif()
endif()
