# Plain data types shared by the cores (header only, standard library).
add_library(poleguard_core_types INTERFACE)
add_library(poleguard::core_types ALIAS poleguard_core_types)
target_include_directories(poleguard_core_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The floor and the camera: ground plane, ground frame, deprojection (Eigen only). The detector finds
# the floor with it, the simulator renders it.
add_library(poleguard_floor_geometry src/ground_plane.cpp)
add_library(poleguard::floor_geometry ALIAS poleguard_floor_geometry)
target_include_directories(poleguard_floor_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_floor_geometry PUBLIC Eigen3::Eigen poleguard::core_types)
# -ffp-contract=off: the same results on any machine (as the detector's and the simulator's cores).
target_compile_options(poleguard_floor_geometry PRIVATE -O3 -ffp-contract=off -Wno-psabi)

# The version --version says (cli_app.hpp): the project's, and the commit configured at.
find_package(Git QUIET)
set(POLEGUARD_GIT_DESCRIBE "not from git")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE describe OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE described)
  if(described EQUAL 0)
    set(POLEGUARD_GIT_DESCRIBE "commit ${describe}")
  endif()
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${CMAKE_BINARY_DIR}/generated/poleguard/version.hpp @ONLY)

# Every program's standard command line (cli_app.hpp: --version, defaults in --help).
add_library(poleguard_cli INTERFACE)
add_library(poleguard::cli ALIAS poleguard_cli)
target_include_directories(poleguard_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(poleguard_cli INTERFACE CLI11::CLI11)

# Core helpers: no LCM.
add_library(poleguard_common
  src/config_reader.cpp
  src/depth_compression.cpp
  src/depth_file.cpp
  src/real_frames.cpp)
add_library(poleguard::common ALIAS poleguard_common)
target_include_directories(poleguard_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
set(POLEGUARD_REAL_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data/real" CACHE PATH "shared/data/real")
target_compile_definitions(poleguard_common PRIVATE POLEGUARD_DEFAULT_REAL_DATA_DIR="${POLEGUARD_REAL_DATA_DIR}")
target_link_libraries(poleguard_common
  PUBLIC yaml-cpp poleguard::core_types
  PRIVATE zstd::libzstd_shared OpenCV::imgcodecs OpenCV::core)

# Process-shell helpers: the buses (LCM live, a log in replay), running a node, signals, status.
add_library(poleguard_process_shell src/process_shell.cpp src/lcm_bus.cpp)
add_library(poleguard::process_shell ALIAS poleguard_process_shell)
target_include_directories(poleguard_process_shell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(poleguard_process_shell PUBLIC PkgConfig::LCM poleguard::lcmtypes PRIVATE spdlog::spdlog)

# PROCESS_STATUS gathered into a table (the launcher's live table, poleguard_status): no LCM.
add_library(poleguard_status_board src/status_board.cpp)
add_library(poleguard::status_board ALIAS poleguard_status_board)
target_include_directories(poleguard_status_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_status_board PUBLIC poleguard::lcmtypes)

# Reading lcm-logger files (tools and the tests' checks).
add_library(poleguard_lcm_log src/lcm_log.cpp)
add_library(poleguard::lcm_log ALIAS poleguard_lcm_log)
target_include_directories(poleguard_lcm_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_lcm_log PUBLIC PkgConfig::LCM poleguard::lcmtypes)

# DEPTH message <-> DepthImage.
add_library(poleguard_depth_message src/depth_message.cpp)
add_library(poleguard::depth_message ALIAS poleguard_depth_message)
target_include_directories(poleguard_depth_message PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_depth_message PUBLIC poleguard::lcmtypes poleguard::core_types PRIVATE poleguard::common)

# Signing and checking authenticated messages (VELOCITY_COMMAND, GROUND_PLANE): libsodium's HMAC-SHA256.
add_library(poleguard_message_auth src/message_auth.cpp)
add_library(poleguard::message_auth ALIAS poleguard_message_auth)
target_include_directories(poleguard_message_auth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_message_auth PUBLIC poleguard::lcmtypes poleguard::common PRIVATE PkgConfig::SODIUM)
