# cartpole_app: what the commands share (the built-in registry, truth
# resolution, one run end to end, run folders, compare, validate);
# cartpole: the command-line program.
file(GLOB CARTPOLE_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/app/*.cpp)
add_library(cartpole_app STATIC ${CARTPOLE_APP_SOURCES})
target_link_libraries(cartpole_app PUBLIC cartpole_core cartpole_truth)
target_include_directories(cartpole_app PRIVATE ${PROJECT_BINARY_DIR}/generated)
# Bullet's headers for its version (provenance), not its libraries: those
# are in the Bullet module, loaded when a Bullet plant is first wanted.
target_include_directories(cartpole_app PRIVATE ${BULLET_INCLUDE_DIRS})
target_compile_options(cartpole_app PRIVATE ${BULLET_CFLAGS_OTHER})
target_compile_definitions(cartpole_app PRIVATE
                           CARTPOLE_BULLET_MODULE="$<TARGET_FILE:cartpole_bullet_module>")
add_dependencies(cartpole_app cartpole_bullet_module)

# cartpole_cli: the subcommands (src/cli), each a body that takes its options
# (commands.h), and the one file that parses them with CLI11
# (command_line.cpp); the program is main.cpp around them. The render
# command's tests (test_render) run it through the same command line.
add_library(cartpole_cli STATIC
  src/cli/command_line.cpp
  src/cli/run_command.cpp
  src/cli/sweep_command.cpp
  src/cli/merge_command.cpp
  src/cli/fixed_time_command.cpp
  src/cli/compare_command.cpp
  src/cli/validate_command.cpp
  src/cli/linearize_command.cpp
  src/cli/list_command.cpp
  src/cli/plot_command.cpp
  src/cli/render_command.cpp
  src/cli/render_after_run.cpp
  src/cli/options_note.cpp
  src/cli/replay_command.cpp
  src/cli/audit_command.cpp
  src/cli/predict_command.cpp
  src/cli/identify_command.cpp
)
target_include_directories(cartpole_cli PUBLIC ${PROJECT_SOURCE_DIR}/src/cli)
target_link_libraries(cartpole_cli PUBLIC cartpole_app cartpole_analysis cartpole_identify cartpole_render
                                   PRIVATE CLI11::CLI11)

add_executable(cartpole src/cli/main.cpp src/cli/stop_signal.cpp)
target_link_libraries(cartpole PRIVATE cartpole_cli)
set_target_properties(cartpole PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(cartpole cartpole_gl)  # loaded at the first frame (cmake/render.cmake)

if(CARTPOLE_BUILD_TESTS)
  add_executable(test_realism
    tests/test_realism.cpp
    tests/test_bullet_closed_loop.cpp
    tests/test_baselines_bullet.cpp
    tests/test_lab_scenario.cpp
    tests/test_truth_scenario_keys.cpp
    tests/test_streaming.cpp
    tests/test_closed_loop.cpp
    tests/test_scenario.cpp
    tests/test_registry.cpp
    tests/test_run_plan.cpp
  )
  target_link_libraries(test_realism PRIVATE cartpole_app GTest::gtest_main)
  gtest_discover_tests(test_realism DISCOVERY_TIMEOUT 60)

  # Its own program: it replaces operator new to count allocations.
  add_executable(test_loop_allocations tests/test_loop_allocations.cpp)
  target_link_libraries(test_loop_allocations PRIVATE cartpole_app GTest::gtest_main)
  gtest_discover_tests(test_loop_allocations DISCOVERY_TIMEOUT 60)

  add_executable(test_cli tests/test_cli.cpp tests/test_linearize_cli.cpp tests/test_registry_cli.cpp
    tests/test_cli_output_folders.cpp tests/test_cli_inputs.cpp tests/test_cli_interrupt.cpp
    tests/test_cli_replay.cpp tests/test_sweep_resume.cpp tests/test_cli_startup.cpp tests/test_cli_children.cpp
    tests/test_cli_full_disk.cpp)
  target_link_libraries(test_cli PRIVATE cartpole_app GTest::gtest_main)
  target_compile_definitions(test_cli PRIVATE CARTPOLE_CLI_PATH="$<TARGET_FILE:cartpole>")
  add_dependencies(test_cli cartpole)
  gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60)
endif()

if(CARTPOLE_BUILD_BENCH)
  add_executable(bench_rollout bench/bench_rollout.cpp)
  target_link_libraries(bench_rollout PRIVATE cartpole_app benchmark::benchmark)
  add_executable(bench_process bench/bench_process.cpp)
  target_link_libraries(bench_process PRIVATE cartpole_subprocess benchmark::benchmark)
  target_compile_definitions(bench_process PRIVATE CARTPOLE_CLI_PATH="$<TARGET_FILE:cartpole>"
                                                   CARTPOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(bench_process cartpole)
endif()
