# The core layers, one library each, in the order docs/architecture.md draws
# them; a library links only the layers below it, and
# cmake/check_layers.cmake fails the build when an include runs upward.
#   cartpole_base      errors, atomic files, number formatting, parameter schemas
#   cartpole_model     nominal and exact models, linearization
#   cartpole_control   controllers and observers          (model)
#   cartpole_plant     analytic plants                    (model)
#   cartpole_sim       references, disturbances, sensor, actuator, the loop
#   cartpole_scenario  registries and the scenario parser (sim)
# No Bullet, no OSMesa in any of them. Each component is a .cpp of its
# folder; the folders are globbed so a new component is only a new file.
file(GLOB CARTPOLE_BASE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/base/*.cpp)
add_library(cartpole_base STATIC ${CARTPOLE_BASE_SOURCES})
target_include_directories(cartpole_base PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(cartpole_base PRIVATE ${CMAKE_DL_LIBS} Boost::headers)  # module_loader.cpp; mean_interval.cpp (Boost.Math)
target_compile_definitions(cartpole_base PUBLIC CARTPOLE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")

add_library(cartpole_model STATIC
  src/model/exact_model.cpp
  src/model/nominal_model.cpp
  src/model/linearization.cpp
  src/model/eigenvalues.cpp
  src/model/flexible_pole.cpp
  src/model/pole_body.cpp
)
target_link_libraries(cartpole_model PUBLIC cartpole_base Eigen3::Eigen)

file(GLOB CARTPOLE_CONTROL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/control/*.cpp)
add_library(cartpole_control STATIC ${CARTPOLE_CONTROL_SOURCES})
target_link_libraries(cartpole_control PUBLIC cartpole_model)

add_library(cartpole_plant STATIC src/plant/analytic_plants.cpp src/plant/bullet_params.cpp src/plant/truth_rules.cpp)
target_link_libraries(cartpole_plant PUBLIC cartpole_model)

file(GLOB CARTPOLE_SIM_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/sim/*.cpp)
add_library(cartpole_sim STATIC ${CARTPOLE_SIM_SOURCES})
target_link_libraries(cartpole_sim PUBLIC cartpole_control cartpole_plant PRIVATE Threads::Threads)

add_library(cartpole_scenario STATIC
  src/scenario/scenario.cpp
  src/scenario/scenario_schema.cpp
  src/scenario/real_key.cpp
)
target_link_libraries(cartpole_scenario PUBLIC cartpole_sim tomlplusplus::tomlplusplus)

# Everything below the app layer, for the tests and benchmarks.
add_library(cartpole_core INTERFACE)
target_link_libraries(cartpole_core INTERFACE cartpole_scenario nlohmann_json::nlohmann_json)

if(CARTPOLE_BUILD_TESTS)
  add_executable(test_core
    tests/test_models.cpp
    tests/test_pole_body.cpp
    tests/test_reference_disturbance.cpp
    tests/test_observer.cpp
    tests/test_aftsmc_do.cpp
    tests/test_afotvsmc.cpp
    tests/test_metrics.cpp
    tests/test_constraints.cpp
    tests/test_trajectory.cpp
    tests/test_linearization.cpp
    tests/test_riccati.cpp
    tests/test_lqr.cpp
    tests/test_pid.cpp
    tests/test_smc.cpp
    tests/test_super_twisting.cpp
    tests/test_base_files.cpp
    tests/test_stream_compare.cpp
    tests/test_output_debris.cpp
    tests/test_child_process.cpp
  )
  target_link_libraries(test_core PRIVATE cartpole_core GTest::gtest_main)
  gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)
endif()
