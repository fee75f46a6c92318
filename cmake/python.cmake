# cartpole_smc: the Python package (pybind11), built into build/python/:
#   build/python/cartpole_smc/_core*.so   the bindings of src/python/
#   build/python/cartpole_smc/*.py, *.pyi the pure-Python part (python/cartpole_smc/)
# Use it with PYTHONPATH=build/python /usr/bin/python3. It is built for
# Debian's interpreter, whatever python3 comes first in PATH.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the bindings are built for")
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG REQUIRED)
# pybind11 adds -flto to the module in Release unless this is set; GCC then
# links it in serial LTRANS jobs, a minute of CI for no measured gain.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)

set(CARTPOLE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/cartpole_smc)
file(GLOB CARTPOLE_PYTHON_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/python/*.cpp)
pybind11_add_module(cartpole_smc_core MODULE ${CARTPOLE_PYTHON_SOURCES})
target_link_libraries(cartpole_smc_core PRIVATE cartpole_analysis cartpole_app cartpole_render)
set_target_properties(cartpole_smc_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CARTPOLE_PYTHON_DIR})

file(GLOB CARTPOLE_PYTHON_FILES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/python/cartpole_smc/*.py ${PROJECT_SOURCE_DIR}/python/cartpole_smc/*.pyi
  ${PROJECT_SOURCE_DIR}/python/cartpole_smc/py.typed)
set(copied "")
foreach(file IN LISTS CARTPOLE_PYTHON_FILES)
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${CARTPOLE_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${CARTPOLE_PYTHON_DIR}/${name}
                     DEPENDS ${file})
  list(APPEND copied ${CARTPOLE_PYTHON_DIR}/${name})
endforeach()
add_custom_target(cartpole_smc_python ALL DEPENDS ${copied})
add_dependencies(cartpole_smc_core cartpole_smc_python cartpole_gl)

if(CARTPOLE_BUILD_TESTS)
  add_test(NAME Python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(Python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CARTPOLE_BUILD_DIR=${PROJECT_BINARY_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    TIMEOUT 600)
endif()
