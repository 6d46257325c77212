# The sensor driver's core: the standard library (and the config reader) only.
add_library(poleguard_sensor_driver_core src/sensor_driver_core.cpp)
add_library(poleguard::sensor_driver_core ALIAS poleguard_sensor_driver_core)
target_include_directories(poleguard_sensor_driver_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poleguard_sensor_driver_core PUBLIC poleguard::common poleguard::core_types)

find_library(FREENECT_LIBRARY freenect REQUIRED)
find_path(FREENECT_INCLUDE_DIR libfreenect.h REQUIRED)
# The process: the Kinect through libfreenect as a node on the bus.
add_executable(poleguard_sensor_driver src/sensor_driver_main.cpp src/kinect_process.cpp)
target_include_directories(poleguard_sensor_driver PRIVATE ${FREENECT_INCLUDE_DIR})
target_link_libraries(poleguard_sensor_driver PRIVATE poleguard::sensor_driver_core poleguard::depth_message
  poleguard::process_shell ${FREENECT_LIBRARY} CLI11::CLI11 spdlog::spdlog)
