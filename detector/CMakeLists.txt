# The detector core: Eigen and the standard library only.
add_library(poleguard_detector_core
  src/ground_plane.cpp
  src/obstacle_detector.cpp
  src/plane_fit.cpp)
add_library(poleguard::detector_core ALIAS poleguard_detector_core)
target_include_directories(poleguard_detector_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_detector_core PUBLIC Eigen3::Eigen poleguard::core_types)
# -ffp-contract=off: the same results whichever vector path runs, on any machine.
target_compile_options(poleguard_detector_core PRIVATE -O3 -ffp-contract=off -Wno-psabi)
