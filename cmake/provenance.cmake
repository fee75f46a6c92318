# The build's version for summary.json "provenance": `git describe` of the
# source tree at configure time, else the project version.
find_package(Git QUIET)
set(CARTPOLE_BUILD_VERSION "${PROJECT_VERSION}")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE _describe OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _describe_rc ERROR_QUIET)
  if(_describe_rc EQUAL 0 AND NOT _describe STREQUAL "")
    set(CARTPOLE_BUILD_VERSION "${PROJECT_VERSION}+${_describe}")
  endif()
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/templates/cartpole_build_info.h.in
               ${PROJECT_BINARY_DIR}/generated/cartpole_build_info.h @ONLY)
