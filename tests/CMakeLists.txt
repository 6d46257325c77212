include(GoogleTest)

add_executable(poleguard_unit_tests
  test_base_link.cpp
  test_config.cpp
  test_control_law.cpp
  test_depth_io.cpp
  test_messages.cpp
  test_obstacle_detector.cpp
  test_p2os.cpp
  test_plane_fit.cpp
  test_real_frames.cpp
  test_replay.cpp
  test_sensor_driver_core.cpp)
target_link_libraries(poleguard_unit_tests PRIVATE
  poleguard::detector_node poleguard::simulator_io poleguard::common poleguard::base_driver_config poleguard::controller_node poleguard::sensor_driver_core GTest::gtest_main)
target_compile_definitions(poleguard_unit_tests PRIVATE
  POLEGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  POLEGUARD_FIXTURE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
gtest_discover_tests(poleguard_unit_tests DISCOVERY_TIMEOUT 60)

# The detector as a real process on a real LCM bus in a private network namespace.
add_test(NAME system.detector_on_private_bus
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/system/detector_system_test.sh
          $<TARGET_FILE:poleguard_detector> $<TARGET_FILE:poleguard_check_detector_log>
          ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
set_tests_properties(system.detector_on_private_bus PROPERTIES TIMEOUT 120)

add_test(NAME system.calibrate_then_detect_on_private_bus
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/system/calibrate_system_test.sh
          $<TARGET_FILE:poleguard_calibrate> $<TARGET_FILE:poleguard_detector>
          $<TARGET_FILE:poleguard_check_detector_log> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures ${POLEGUARD_REAL_DATA_DIR})
set_tests_properties(system.calibrate_then_detect_on_private_bus PROPERTIES TIMEOUT 120)

add_executable(poleguard_check_detector_log check_detector_log.cpp)
target_link_libraries(poleguard_check_detector_log PRIVATE poleguard::detector_node)

add_executable(poleguard_check_controller_log check_controller_log.cpp)
target_link_libraries(poleguard_check_controller_log PRIVATE poleguard::lcmtypes poleguard::common PkgConfig::LCM)

add_test(NAME system.controller_on_private_bus
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/system/controller_system_test.sh
          $<TARGET_FILE:poleguard_controller> $<TARGET_FILE:poleguard_check_controller_log> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
set_tests_properties(system.controller_on_private_bus PROPERTIES TIMEOUT 120)

add_executable(poleguard_check_base_log check_base_log.cpp)
target_link_libraries(poleguard_check_base_log PRIVATE poleguard::lcmtypes poleguard::common PkgConfig::LCM)

add_test(NAME system.base_driver_with_emulated_pioneer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/system/base_driver_system_test.sh
          $<TARGET_FILE:poleguard_base_driver> $<TARGET_FILE:poleguard_emulated_pioneer>
          $<TARGET_FILE:poleguard_send_velocity> $<TARGET_FILE:poleguard_check_base_log>)
set_tests_properties(system.base_driver_with_emulated_pioneer PROPERTIES TIMEOUT 120)

# libFuzzer targets for every decoder and the P2OS parser, built with clang in build-fuzz/, 20 s each.
add_test(NAME fuzz.p2os_and_messages COMMAND ${PROJECT_SOURCE_DIR}/scripts/run_fuzzers.sh 20)
set_tests_properties(fuzz.p2os_and_messages PROPERTIES TIMEOUT 1200
  ENVIRONMENT "POLEGUARD_FUZZ_BUILD_DIR=${CMAKE_BINARY_DIR}/fuzz-clang")

add_executable(poleguard_check_depth_log check_depth_log.cpp)
target_link_libraries(poleguard_check_depth_log PRIVATE poleguard::depth_message poleguard::common PkgConfig::LCM)

add_test(NAME system.sensor_driver_under_fakenect
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/system/sensor_driver_system_test.sh
          $<TARGET_FILE:poleguard_sensor_driver> $<TARGET_FILE:poleguard_check_depth_log>
          ${POLEGUARD_REAL_DATA_DIR}/open3d_testdata/examples/TestData/RGBD/other_formats/NYU_depth.pgm
          $<TARGET_FILE:poleguard_fakenect_dump> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/detector_replay_input.lcmlog)
set_tests_properties(system.sensor_driver_under_fakenect PROPERTIES TIMEOUT 120)
