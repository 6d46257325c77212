# The controller's core: the standard library only.
add_library(poleguard_controller_core src/control_law.cpp)
add_library(poleguard::controller_core ALIAS poleguard_controller_core)
target_include_directories(poleguard_controller_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
