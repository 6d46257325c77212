# libFuzzer targets; only with clang (scripts/run_fuzzers.sh configures that build).
foreach(target p2os_fuzz messages_fuzz)
  add_executable(poleguard_${target} ${target}.cpp)
  target_compile_options(poleguard_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(poleguard_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_link_libraries(poleguard_p2os_fuzz PRIVATE poleguard::p2os)
target_link_libraries(poleguard_messages_fuzz PRIVATE poleguard::depth_message poleguard::common poleguard::controller_node)
