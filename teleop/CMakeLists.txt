# poleguard_teleop: keys and joystick to VELOCITY_REQUEST (issue 17). The core is pure.
add_library(poleguard_teleop_core src/teleop_core.cpp)
add_library(poleguard::teleop_core ALIAS poleguard_teleop_core)
target_include_directories(poleguard_teleop_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_executable(poleguard_teleop src/teleop_main.cpp src/teleop_process.cpp)
target_link_libraries(poleguard_teleop PRIVATE poleguard::teleop_core poleguard::process_shell poleguard::message_auth
  poleguard::lcmtypes poleguard::common CLI11::CLI11 spdlog::spdlog)
