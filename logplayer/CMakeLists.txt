# The replay plan (the standard library only) and poleguard_logplayer.
add_library(poleguard_logplayer_core src/playback.cpp)
add_library(poleguard::logplayer_core ALIAS poleguard_logplayer_core)
target_include_directories(poleguard_logplayer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The player as a node on a bus (poleguard_logplayer, and its timing benchmark).
add_library(poleguard_logplayer_process src/logplayer_process.cpp)
add_library(poleguard::logplayer_process ALIAS poleguard_logplayer_process)
target_link_libraries(poleguard_logplayer_process PUBLIC poleguard::logplayer_core poleguard::process_shell PRIVATE poleguard::lcm_log spdlog::spdlog)

add_executable(poleguard_logplayer src/logplayer_main.cpp)
target_link_libraries(poleguard_logplayer PRIVATE poleguard::logplayer_process CLI11::CLI11 spdlog::spdlog)
