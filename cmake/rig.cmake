# The rig: recordings, k-step prediction and identification (docs/recordings.md).
# cartpole_identify: the fit (Ceres Solver, libceres-dev), apart so that only
# what fits links Ceres.
find_package(Ceres REQUIRED)
add_library(cartpole_identify STATIC src/analysis/identification.cpp)
target_link_libraries(cartpole_identify PUBLIC cartpole_analysis PRIVATE Ceres::ceres)

if(CARTPOLE_BUILD_TESTS)
  add_executable(test_rig tests/test_recording.cpp tests/test_prediction.cpp)
  target_link_libraries(test_rig PRIVATE cartpole_identify GTest::gtest_main)
  gtest_discover_tests(test_rig DISCOVERY_TIMEOUT 60)
  add_executable(test_rig_cli tests/test_rig_cli.cpp)
  target_link_libraries(test_rig_cli PRIVATE cartpole_base GTest::gtest_main)
  target_compile_definitions(test_rig_cli PRIVATE CARTPOLE_CLI_PATH="$<TARGET_FILE:cartpole>")
  add_dependencies(test_rig_cli cartpole)
  gtest_discover_tests(test_rig_cli DISCOVERY_TIMEOUT 60)
endif()

if(CARTPOLE_BUILD_BENCH)
  add_executable(bench_rig bench/bench_rig.cpp)
  target_link_libraries(bench_rig PRIVATE cartpole_identify benchmark::benchmark)
  target_compile_definitions(bench_rig PRIVATE CARTPOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
