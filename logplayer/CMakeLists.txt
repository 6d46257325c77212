# The replay plan (the standard library only) and poleguard_logplayer.
add_library(poleguard_logplayer_core src/playback.cpp)
add_library(poleguard::logplayer_core ALIAS poleguard_logplayer_core)
target_include_directories(poleguard_logplayer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_executable(poleguard_logplayer src/logplayer_main.cpp src/logplayer_process.cpp)
target_link_libraries(poleguard_logplayer PRIVATE poleguard::logplayer_core poleguard::process_shell poleguard::lcm_log CLI11::CLI11 spdlog::spdlog)
