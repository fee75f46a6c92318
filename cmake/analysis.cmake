# cartpole_studies: the work done on worker threads: many rollouts of one
# scenario (parameter sweeps: grid, Monte Carlo, shards, the resumable
# journal; the fixed-time study), with their statistics and files, and the
# gnuplot runner, which draws its figures on the same workers.
add_library(cartpole_studies STATIC
  src/analysis/plot.cpp
  src/analysis/statistics.cpp
  src/analysis/sample_stream.cpp
  src/analysis/sweep_spec.cpp
  src/analysis/sweep_description.cpp
  src/analysis/sweep_row.cpp
  src/analysis/sweep_summary.cpp
  src/analysis/progress.cpp
  src/analysis/parallel.cpp
  src/analysis/sweep.cpp
  src/analysis/sweep_io.cpp
  src/analysis/sweep_journal.cpp
  src/analysis/fixed_time_bound.cpp
  src/analysis/fixed_time_study.cpp
)
target_link_libraries(cartpole_studies PUBLIC cartpole_app cartpole_core Threads::Threads)

# cartpole_analysis: what the studies and compares are shown as: the
# figures, the compare figures and report, the paper's claims, the audit.
add_library(cartpole_analysis STATIC
  src/analysis/audit.cpp
  src/analysis/compare_set.cpp
  src/analysis/compare_figures.cpp
  src/analysis/markdown.cpp
  src/analysis/scenario_diff.cpp
  src/analysis/compare_report.cpp
  src/analysis/run_overlay.cpp
  src/analysis/sweep_plots.cpp
  src/analysis/sweep_flow.cpp
  src/analysis/axis_text.cpp
  src/analysis/fixed_time_outputs.cpp
  src/analysis/prediction_study.cpp
  src/analysis/prediction_report.cpp
)
target_link_libraries(cartpole_analysis PUBLIC cartpole_studies)

if(CARTPOLE_BUILD_TESTS)
  # stb_image (optional) lets the figure tests look at pixels, not only headers.
  pkg_check_modules(STB IMPORTED_TARGET stb)
  add_executable(test_analysis
    tests/test_analysis_statistics.cpp
    tests/test_analysis_plot.cpp
    tests/test_analysis_compare.cpp
    tests/test_analysis_fixed_time.cpp
    tests/test_sweep_spec.cpp
    tests/test_sweep_run.cpp
    tests/test_sweep_cli.cpp
    tests/test_sweep_flow.cpp
    tests/test_report_setup.cpp
    tests/test_report_markdown.cpp
    tests/test_claims.cpp
    tests/test_report_outcome.cpp
    tests/test_report_labels.cpp
    tests/test_report_sweep_plots.cpp
    tests/test_report_plot_cli.cpp
    tests/test_report_progress.cpp
    tests/test_report_audit.cpp
  )
  target_link_libraries(test_analysis PRIVATE cartpole_analysis GTest::gtest_main)
  if(STB_FOUND)
    target_link_libraries(test_analysis PRIVATE PkgConfig::STB)
    target_compile_definitions(test_analysis PRIVATE CARTPOLE_HAVE_STB=1)
  endif()
  target_compile_definitions(test_analysis PRIVATE CARTPOLE_CLI_PATH="$<TARGET_FILE:cartpole>")
  add_dependencies(test_analysis cartpole)
  gtest_discover_tests(test_analysis DISCOVERY_TIMEOUT 60)

  # The threaded code alone (sweep and fixed-time workers, gnuplot's
  # figures, the renderer's stdin feeder, a run's CSV writer): small enough
  # for .ci/run to build under ThreadSanitizer, without cartpole_analysis.
  add_executable(test_threads tests/test_threads.cpp)
  target_include_directories(test_threads PRIVATE ${PROJECT_SOURCE_DIR}/src/render)
  target_link_libraries(test_threads PRIVATE cartpole_studies cartpole_subprocess GTest::gtest_main)
  gtest_discover_tests(test_threads DISCOVERY_TIMEOUT 60)
endif()
