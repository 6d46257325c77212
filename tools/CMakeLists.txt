add_executable(poleguard_make_detector_fixture make_detector_fixture.cpp)
target_link_libraries(poleguard_make_detector_fixture PRIVATE poleguard::detector_process poleguard::controller_process
  poleguard::simulator_core CLI11::CLI11)

add_executable(poleguard_detector_demo detector_demo.cpp)
target_link_libraries(poleguard_detector_demo PRIVATE poleguard::detector_node poleguard::simulator_core
  poleguard::common CLI11::CLI11 OpenCV::imgproc OpenCV::imgcodecs OpenCV::core)

add_executable(poleguard_send_velocity send_velocity.cpp)
target_link_libraries(poleguard_send_velocity PRIVATE poleguard::process_shell poleguard::message_auth CLI11::CLI11)

add_executable(poleguard_keygen keygen.cpp)
target_link_libraries(poleguard_keygen PRIVATE poleguard::message_auth CLI11::CLI11)

add_executable(poleguard_fakenect_dump fakenect_dump.cpp)
target_link_libraries(poleguard_fakenect_dump PRIVATE poleguard::lcm_log poleguard::depth_message poleguard::common PkgConfig::LCM CLI11::CLI11)

add_executable(poleguard_scenario_report scenario_report.cpp run_summary.cpp run_pictures.cpp)
target_link_libraries(poleguard_scenario_report PRIVATE poleguard::simulator_io poleguard::simulator_pictures poleguard::detector_io poleguard::lcmtypes
  poleguard::common poleguard::lcm_log PkgConfig::LCM CLI11::CLI11 OpenCV::imgproc OpenCV::imgcodecs OpenCV::core)

add_executable(poleguard_latency_report latency_report.cpp)
target_link_libraries(poleguard_latency_report PRIVATE poleguard::lcm_log poleguard::lcmtypes poleguard::common poleguard::cli PkgConfig::LCM)

add_executable(poleguard_bad_input bad_input.cpp)
target_link_libraries(poleguard_bad_input PRIVATE poleguard::lcmtypes poleguard::process_shell CLI11::CLI11)

add_executable(poleguard_noisy_line noisy_line.cpp)
target_link_libraries(poleguard_noisy_line PRIVATE poleguard::p2os_transport poleguard::process_shell CLI11::CLI11)

add_executable(poleguard_send_plane send_plane.cpp)
target_link_libraries(poleguard_send_plane PRIVATE poleguard::detector_node poleguard::process_shell poleguard::message_auth
  CLI11::CLI11)

add_executable(poleguard_make_fuzz_seeds make_fuzz_seeds.cpp)
target_link_libraries(poleguard_make_fuzz_seeds PRIVATE poleguard::detector_node poleguard::simulator_core poleguard::p2os
  poleguard::message_auth CLI11::CLI11)

add_executable(poleguard_draw_world draw_world.cpp)
target_link_libraries(poleguard_draw_world PRIVATE poleguard::simulator_io poleguard::simulator_pictures CLI11::CLI11 OpenCV::imgcodecs)

add_executable(poleguard_sweep_report sweep_report.cpp)
target_link_libraries(poleguard_sweep_report PRIVATE poleguard::cli)

add_executable(poleguard_pick_goal pick_goal.cpp)
target_link_libraries(poleguard_pick_goal PRIVATE poleguard::simulator_io CLI11::CLI11)

add_executable(poleguard_send_goal send_goal.cpp)
target_link_libraries(poleguard_send_goal PRIVATE poleguard::process_shell poleguard::message_auth poleguard::lcmtypes CLI11::CLI11)

add_executable(poleguard_status status.cpp)
target_link_libraries(poleguard_status PRIVATE poleguard::process_shell poleguard::status_board poleguard::lcmtypes CLI11::CLI11)

# What a recording holds (the summary as a core, log_summary.hpp; the tool reads the file).
add_library(poleguard_log_summary_core log_summary.cpp)
target_include_directories(poleguard_log_summary_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(poleguard_log_summary_core PUBLIC poleguard::lcmtypes poleguard::common poleguard::status_board)
add_executable(poleguard_log_summary log_summary_main.cpp)
target_link_libraries(poleguard_log_summary PRIVATE poleguard_log_summary_core poleguard::lcm_log CLI11::CLI11)
