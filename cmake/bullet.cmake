# Bullet ground truth and the URDF truth model.
#   cartpole_truth   URDF -> CartPoleParams (urdfdom)
#   cartpole_bullet  BulletPlant: the cart-pole as a double-precision btMultiBody
#   cartpole_bullet_module  build/cartpole_bullet.so: BulletPlant and validate's
#                    checks, loaded by app/bullet_module.cpp when first wanted,
#                    so that programs which never use Bullet never load it
# Debian's CMake FindBullet is float32 only; pkg-config's bullet-float64 adds
# -DBT_USE_DOUBLE_PRECISION, and a float/double mix fails at link time.
find_package(urdfdom REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

add_library(cartpole_truth STATIC src/model/urdf_truth.cpp src/model/urdf_prescan.cpp)
target_link_libraries(cartpole_truth PUBLIC cartpole_model PRIVATE urdfdom::urdfdom_model tinyxml)

# Bullet stays out of the public header (pimpl), so it is a private dependency.
add_library(cartpole_bullet STATIC src/plant/bullet_plant.cpp src/plant/end_stop_constraint.cpp)
target_link_libraries(cartpole_bullet PUBLIC cartpole_plant PRIVATE PkgConfig::BULLET)

add_library(cartpole_bullet_module MODULE src/engine/bullet_module.cpp
            src/engine/validate_bullet.cpp src/engine/validate_engine_truth.cpp)
target_link_libraries(cartpole_bullet_module PRIVATE cartpole_bullet cartpole_core)
set_target_properties(cartpole_bullet_module PROPERTIES OUTPUT_NAME cartpole_bullet PREFIX ""
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(CARTPOLE_BUILD_TESTS)
  # The tests also drive raw btMultiBody objects to pin down Bullet's behaviour.
  add_executable(test_bullet
    tests/test_bullet_plant.cpp
    tests/test_urdf_truth.cpp
    tests/test_truth_friction.cpp
    tests/test_truth_tip_mass.cpp
    tests/test_truth_end_stops.cpp
    tests/test_truth_flexible_pole.cpp
    tests/test_truth_pole_contact.cpp
  )
  target_link_libraries(test_bullet PRIVATE cartpole_bullet cartpole_truth PkgConfig::BULLET
                        GTest::gtest_main)
  gtest_discover_tests(test_bullet DISCOVERY_TIMEOUT 60)
endif()

if(CARTPOLE_BUILD_BENCH)
  add_executable(bench_bullet bench/bench_bullet.cpp)
  target_link_libraries(bench_bullet PRIVATE cartpole_bullet PkgConfig::BULLET benchmark::benchmark)
endif()
