cmake_minimum_required(VERSION 3.25)
project(cartpole_smc VERSION 0.1.0 LANGUAGES CXX)

# A C++20 testbed: sliding-mode controllers designed on a textbook cart-pole
# model, run against analytic plants and a Bullet btMultiBody ground truth.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CARTPOLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CARTPOLE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CARTPOLE_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(CARTPOLE_TSAN "Build with ThreadSanitizer (not with CARTPOLE_SANITIZE)" OFF)
option(CARTPOLE_FUZZ "Build the libFuzzer targets fuzz_* (needs clang: CXX=clang++)" OFF)
option(CARTPOLE_BUILD_PYTHON "Build the cartpole_smc Python module (pybind11) into build/python" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# The static libraries go into modules: cartpole_gl.so (the renderer,
# loaded on first use) and the Python extension.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(CARTPOLE_SANITIZE)
  # UBSan without its alignment and null checks: they made this build ~35%
  # slower to compile (CLI11 and Eigen code), and ASan reports a null
  # dereference itself; every other UBSan check stays on.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=alignment,null -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CARTPOLE_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=thread)
endif()
if(CARTPOLE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CARTPOLE_FUZZ needs clang: configure with CXX=clang++ (apt-get install clang libclang-rt-14-dev)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math's Student t (analysis/statistics.cpp)

if(CARTPOLE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(CARTPOLE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# One file per module; each defines its library and its tests.
include(cmake/provenance.cmake)
include(cmake/core.cmake)
include(cmake/render.cmake)
include(cmake/bullet.cmake)
include(cmake/analysis.cmake)
include(cmake/cli.cmake)
include(cmake/rig.cmake)
include(cmake/fuzz.cmake)
if(CARTPOLE_BUILD_PYTHON)
  include(cmake/python.cmake)
endif()

if(CARTPOLE_BUILD_TESTS)
  # The layers of docs/architecture.md: no include may run upward; the
  # fixture, which has one that does, must be refused.
  add_test(NAME Layers.NoIncludeRunsUpward
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
  add_test(NAME Layers.AnUpwardIncludeIsRefused
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/tests/layering_fixture
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
  set_tests_properties(Layers.AnUpwardIncludeIsRefused PROPERTIES
                       PASS_REGULAR_EXPRESSION "model/upward.h \\(model, layer 1\\) includes sim")
endif()
