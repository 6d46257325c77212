# poleguard_launch: the launch config and restart policy (yaml-cpp via common), and the supervisor.
add_library(poleguard_launch_core src/launch_config.cpp)
add_library(poleguard::launch_core ALIAS poleguard_launch_core)
target_include_directories(poleguard_launch_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_launch_core PUBLIC poleguard::common)

add_executable(poleguard_launch src/launch_main.cpp src/supervisor.cpp)
target_link_libraries(poleguard_launch PRIVATE poleguard::launch_core poleguard::status_board poleguard::process_shell CLI11::CLI11 spdlog::spdlog)
