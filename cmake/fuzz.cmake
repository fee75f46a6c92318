# Fuzzing. The seed and regression corpora under tests/fuzz/<target>/ run as
# ordinary tests (test_fuzz_corpora) in every build; -DCARTPOLE_FUZZ=ON (with
# clang: CXX=clang++) also builds the libFuzzer binaries fuzz_<target>.
set(CARTPOLE_FUZZ_TARGETS scenario trajectory urdf sweep_spec)
# Each entry links only the library it fuzzes.
set(_fuzz_scenario_lib cartpole_app)
set(_fuzz_trajectory_lib cartpole_sim)
set(_fuzz_urdf_lib cartpole_truth)
set(_fuzz_sweep_spec_lib cartpole_studies)
foreach(target IN LISTS CARTPOLE_FUZZ_TARGETS)
  add_library(cartpole_fuzz_${target} STATIC tests/fuzz/fuzz_${target}.cpp)
  target_include_directories(cartpole_fuzz_${target} PUBLIC ${PROJECT_SOURCE_DIR}/tests/fuzz)
  target_link_libraries(cartpole_fuzz_${target} PUBLIC ${_fuzz_${target}_lib})
endforeach()

if(CARTPOLE_BUILD_TESTS)
  add_executable(test_fuzz_corpora tests/test_fuzz_corpora.cpp)
  target_include_directories(test_fuzz_corpora PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  foreach(target IN LISTS CARTPOLE_FUZZ_TARGETS)
    target_link_libraries(test_fuzz_corpora PRIVATE cartpole_fuzz_${target})
  endforeach()
  target_link_libraries(test_fuzz_corpora PRIVATE GTest::gtest_main)
  target_compile_definitions(test_fuzz_corpora PRIVATE CARTPOLE_FUZZ_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz")
  gtest_discover_tests(test_fuzz_corpora DISCOVERY_TIMEOUT 60)
endif()

if(CARTPOLE_FUZZ)
  foreach(target IN LISTS CARTPOLE_FUZZ_TARGETS)
    add_executable(fuzz_${target} tests/fuzz/libfuzzer_main.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE CARTPOLE_FUZZ_ENTRY=${target})
    target_link_libraries(fuzz_${target} PRIVATE cartpole_fuzz_${target})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
