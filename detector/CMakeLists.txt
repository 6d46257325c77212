# The detector core: Eigen and the standard library only.
add_library(poleguard_detector_core
  src/calibration.cpp
  src/calibration_mask.cpp
  src/detect_literal.cpp
  src/grid_cells.cpp
  src/obstacle_detector.cpp
  src/plane_fit.cpp)
add_library(poleguard::detector_core ALIAS poleguard_detector_core)
target_include_directories(poleguard_detector_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_detector_core PUBLIC Eigen3::Eigen poleguard::core_types poleguard::floor_geometry)
# -ffp-contract=off: the same results whichever vector path runs, on any machine.
target_compile_options(poleguard_detector_core PRIVATE -O3 -ffp-contract=off -Wno-psabi)

# Files and configuration (yaml-cpp, OpenCV imgcodecs).
add_library(poleguard_detector_io
  src/detection_pictures.cpp
  src/detector_config.cpp
  src/plane_file.cpp)
add_library(poleguard::detector_io ALIAS poleguard_detector_io)
target_link_libraries(poleguard_detector_io
  PUBLIC poleguard::detector_core poleguard::common poleguard::message_auth
  PUBLIC OpenCV::core
  PRIVATE OpenCV::imgcodecs OpenCV::imgproc)

# Between the core and LCM messages.
add_library(poleguard_detector_node
  src/detector_messages.cpp
  src/detector_node.cpp
  src/detector_log.cpp)
add_library(poleguard::detector_node ALIAS poleguard_detector_node)
target_link_libraries(poleguard_detector_node
  PUBLIC poleguard::detector_io poleguard::lcmtypes poleguard::depth_message PkgConfig::LCM PRIVATE poleguard::lcm_log)

# The detector as a node on a bus (live LCM or a log).
add_library(poleguard_detector_process src/detector_process.cpp)
add_library(poleguard::detector_process ALIAS poleguard_detector_process)
target_link_libraries(poleguard_detector_process PUBLIC poleguard::detector_node poleguard::process_shell PRIVATE spdlog::spdlog)

add_executable(poleguard_detector src/detector_main.cpp)
target_link_libraries(poleguard_detector PRIVATE poleguard::detector_process CLI11::CLI11 spdlog::spdlog)

add_executable(poleguard_calibrate src/calibrate_main.cpp src/calibrate_run.cpp)
target_link_libraries(poleguard_calibrate PRIVATE poleguard::detector_node poleguard::process_shell CLI11::CLI11 spdlog::spdlog)
