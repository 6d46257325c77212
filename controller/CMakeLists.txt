# The controller's core: the standard library only.
add_library(poleguard_controller_core
  src/controller.cpp
  src/controller_goal.cpp
  src/frame_inputs.cpp
  src/stuck_recovery.cpp
  src/paper_law.cpp
  src/map_guard.cpp
  src/memory_guard.cpp
  src/rate_limiter.cpp
  src/request_arbiter.cpp
  src/request_guard.cpp
  src/goal_planner.cpp
  src/local_map.cpp
  src/motion_check.cpp
  src/open_side.cpp
  src/near_memory.cpp)
add_library(poleguard::controller_core ALIAS poleguard_controller_core)
target_include_directories(poleguard_controller_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_controller_core PUBLIC poleguard::core_types)

# Config, message translation and the node between them.
add_library(poleguard_controller_node
  src/controller_config.cpp
  src/controller_messages.cpp
  src/controller_node.cpp)
add_library(poleguard::controller_node ALIAS poleguard_controller_node)
target_link_libraries(poleguard_controller_node PUBLIC poleguard::controller_core poleguard::common poleguard::message_auth poleguard::lcmtypes)

# The controller as a node on a bus (live LCM or a log).
add_library(poleguard_controller_process src/controller_process.cpp)
add_library(poleguard::controller_process ALIAS poleguard_controller_process)
target_link_libraries(poleguard_controller_process PUBLIC poleguard::controller_node poleguard::process_shell)

add_executable(poleguard_controller src/controller_main.cpp)
target_link_libraries(poleguard_controller PRIVATE poleguard::controller_process CLI11::CLI11 spdlog::spdlog)
