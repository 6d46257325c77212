# The simulator's core: Eigen and the standard library only.
add_library(poleguard_simulator_core src/depth_renderer.cpp)
add_library(poleguard::simulator_core ALIAS poleguard_simulator_core)
target_include_directories(poleguard_simulator_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_simulator_core PUBLIC Eigen3::Eigen poleguard::core_types poleguard::detector_core)
