# The P2OS core, the client's link state machine and the emulated robot: bytes and time in and out,
# the standard library only.
add_library(poleguard_p2os
  src/base_link.cpp
  src/emulated_pioneer.cpp
  src/p2os.cpp)
add_library(poleguard::p2os ALIAS poleguard_p2os)
target_include_directories(poleguard_p2os PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_p2os PUBLIC poleguard::core_types)

# Serial, TCP and pseudo-terminal descriptors for the process shells.
add_library(poleguard_p2os_transport src/transport.cpp)
add_library(poleguard::p2os_transport ALIAS poleguard_p2os_transport)
target_include_directories(poleguard_p2os_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_p2os_transport PRIVATE util)

# Which VELOCITY_COMMANDs a base acts on (base_driver, and the simulator when it is the base).
add_library(poleguard_command_intake src/command_intake.cpp)
add_library(poleguard::command_intake ALIAS poleguard_command_intake)
target_include_directories(poleguard_command_intake PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_command_intake PUBLIC poleguard::message_auth poleguard::lcmtypes)

add_library(poleguard_base_driver_config src/base_driver_config.cpp)
add_library(poleguard::base_driver_config ALIAS poleguard_base_driver_config)
target_link_libraries(poleguard_base_driver_config PUBLIC poleguard::p2os poleguard::common poleguard::message_auth)

# The process: the link to the robot as a node on the bus.
add_executable(poleguard_base_driver src/base_driver_main.cpp src/base_driver_process.cpp)
target_link_libraries(poleguard_base_driver PRIVATE poleguard::base_driver_config poleguard::p2os_transport
  poleguard::command_intake poleguard::process_shell CLI11::CLI11 spdlog::spdlog)

add_executable(poleguard_emulated_pioneer src/emulated_pioneer_main.cpp)
target_link_libraries(poleguard_emulated_pioneer PRIVATE poleguard::p2os poleguard::p2os_transport
  poleguard::process_shell CLI11::CLI11)
