poleguard_add_lcmtypes(poleguard_lcmtypes
  PACKAGE poleguard
  JAR poleguard_lcmtypes_java
  FILES
    base_state_t.lcm
    depth_image_t.lcm
    depth_validity_t.lcm
    ground_plane_t.lcm
    obstacle_grid_t.lcm
    process_status_t.lcm
    sim_truth_t.lcm
    velocity_command_t.lcm)
add_library(poleguard::lcmtypes ALIAS poleguard_lcmtypes)
