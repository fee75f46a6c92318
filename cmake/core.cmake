# cartpole_base: errors, atomic files, number formatting. Below everything.
add_library(cartpole_base STATIC
  src/base/atomic_file.cpp
  src/base/number_format.cpp
)
target_include_directories(cartpole_base PUBLIC ${PROJECT_SOURCE_DIR}/include)

# cartpole_core: models, controllers, observers, references, disturbances,
# scenarios, analytic plants and the rollout loop. No Bullet, no OSMesa.
add_library(cartpole_core STATIC
  src/model/exact_model.cpp
  src/model/nominal_model.cpp
  src/plant/analytic_plants.cpp
  src/sim/trajectory_csv.cpp
  src/sim/reference.cpp
  src/sim/disturbance.cpp
  src/sim/rollout.cpp
  src/sim/metrics.cpp
  src/sim/run_output.cpp
  src/sim/sensor.cpp
  src/sim/actuator.cpp
  src/control/aftsmc_do.cpp
  src/control/afotvsmc.cpp
  src/control/simple_controllers.cpp
  src/control/controller_factory.cpp
  src/scenario/scenario.cpp
  src/scenario/scenario_schema.cpp
)
target_include_directories(cartpole_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(cartpole_core PUBLIC cartpole_base Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_definitions(cartpole_core PUBLIC CARTPOLE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")

if(CARTPOLE_BUILD_TESTS)
  add_executable(test_core
    tests/test_models.cpp
    tests/test_reference_disturbance.cpp
    tests/test_observer.cpp
    tests/test_aftsmc_do.cpp
    tests/test_afotvsmc.cpp
    tests/test_closed_loop.cpp
    tests/test_scenario.cpp
    tests/test_metrics.cpp
  )
  target_link_libraries(test_core PRIVATE cartpole_core GTest::gtest_main)
  gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)
endif()
