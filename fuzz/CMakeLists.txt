# libFuzzer targets; only with clang (scripts/run_fuzzers.sh configures that build, where every
# library is compiled with coverage and the sanitizers: see the top-level CMakeLists.txt).
foreach(target p2os_fuzz messages_fuzz)
  add_executable(poleguard_${target} ${target}.cpp)
  target_link_options(poleguard_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(poleguard_p2os_fuzz PRIVATE poleguard::p2os)
target_link_libraries(poleguard_messages_fuzz PRIVATE poleguard::detector_node poleguard::controller_node
  poleguard::command_intake poleguard::message_auth poleguard::depth_message poleguard::common)
