# The simulator's core: Eigen and the standard library only.
add_library(poleguard_simulator_core src/depth_renderer.cpp src/row_workers.cpp src/simulation.cpp src/sonar_model.cpp)
add_library(poleguard::simulator_core ALIAS poleguard_simulator_core)
target_include_directories(poleguard_simulator_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(poleguard_simulator_core PUBLIC Eigen3::Eigen poleguard::core_types poleguard::floor_geometry
  PRIVATE Threads::Threads)
# -ffp-contract=off: the same frames on any machine, whatever it can fuse.
target_compile_options(poleguard_simulator_core PRIVATE -O3 -ffp-contract=off -fno-math-errno)

# World files (yaml-cpp).
add_library(poleguard_simulator_io src/world_file.cpp src/world_builder.cpp src/world_families.cpp src/simulator_config.cpp
  src/operator_script.cpp)
add_library(poleguard::simulator_io ALIAS poleguard_simulator_io)
target_link_libraries(poleguard_simulator_io PUBLIC poleguard::simulator_core poleguard::common poleguard::message_auth)

# The process: the simulation as a node on the bus, in lockstep or real time.
add_executable(poleguard_simulator src/simulator_main.cpp src/simulator_process.cpp)
target_link_libraries(poleguard_simulator PRIVATE poleguard::simulator_io poleguard::detector_io poleguard::depth_message
  poleguard::p2os poleguard::p2os_transport poleguard::command_intake
  poleguard::lcmtypes poleguard::process_shell CLI11::CLI11 spdlog::spdlog OpenCV::imgcodecs)

# Pictures of worlds and runs (OpenCV), for reports and tools.
add_library(poleguard_simulator_pictures src/world_picture.cpp)
add_library(poleguard::simulator_pictures ALIAS poleguard_simulator_pictures)
target_link_libraries(poleguard_simulator_pictures PUBLIC poleguard::simulator_core OpenCV::core PRIVATE OpenCV::imgproc)
