poleguard_add_lcmtypes(poleguard_lcmtypes
  PACKAGE poleguard
  JAR poleguard_lcmtypes_java
  FILES
    auth_tag_t.lcm
    base_state_t.lcm
    depth_image_t.lcm
    depth_validity_t.lcm
    ground_plane_t.lcm
    local_map_t.lcm
    obstacle_grid_t.lcm
    process_status_t.lcm
    sim_truth_t.lcm
    sonar_reading_t.lcm
    velocity_command_t.lcm
    velocity_request_t.lcm
    goal_t.lcm
    goal_status_t.lcm)
add_library(poleguard::lcmtypes ALIAS poleguard_lcmtypes)
# lcm-gen 1.3.1's C++ decodes doubles and floats by writing them through int64_t* and int32_t*
# (__double_decode_array casts), which breaks strict aliasing: with -O3 a value-initialised message
# read its double and float fields back as 0 after a successful decode. Everything that includes the
# generated headers gets -fno-strict-aliasing.
target_compile_options(poleguard_lcmtypes INTERFACE -fno-strict-aliasing)
