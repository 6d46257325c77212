# The P2OS core, the client's link state machine and the emulated robot: bytes and time in and out,
# the standard library only.
add_library(poleguard_p2os
  src/base_link.cpp
  src/emulated_pioneer.cpp
  src/p2os.cpp)
add_library(poleguard::p2os ALIAS poleguard_p2os)
target_include_directories(poleguard_p2os PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
