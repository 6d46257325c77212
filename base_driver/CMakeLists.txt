# The P2OS core: bytes in and out, the standard library only.
add_library(poleguard_p2os src/p2os.cpp)
add_library(poleguard::p2os ALIAS poleguard_p2os)
target_include_directories(poleguard_p2os PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
