# The viewer's picture (OpenCV core and imgproc, the detector's pictures) and poleguard_viewer.
add_library(poleguard_viewer_core src/viewer_picture.cpp)
add_library(poleguard::viewer_core ALIAS poleguard_viewer_core)
target_include_directories(poleguard_viewer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_viewer_core PUBLIC poleguard::detector_io OpenCV::core PRIVATE OpenCV::imgproc)

add_executable(poleguard_viewer src/viewer_main.cpp src/viewer_process.cpp)
target_link_libraries(poleguard_viewer PRIVATE poleguard::viewer_core poleguard::detector_node poleguard::process_shell
  CLI11::CLI11 spdlog::spdlog OpenCV::highgui OpenCV::imgcodecs)
