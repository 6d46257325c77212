# poleguard_detector. Every key is optional; these are the defaults (the paper's parameters, but for
# grid.cell_size_m and pole_min_block_px: the paper's values are beside them).
floor_tolerance_m: 0.05        # tau: |height| <= tau is floor
max_obstacle_height_m: 0.5     # tau_h: higher points are passed under
min_depth_m: 0.3               # nearer readings count as no reading
max_depth_m: 10.0              # farther readings count as no reading
min_obstacle_points: 1         # obstacle points a cell needs (the paper: 1)
drop_depth_m: 0.10             # a drop point lies deeper below the floor than this
drop_depth_per_m: 0.03         #   plus this times its depth (a calibration's tilt grows with range)
min_drop_points: 2             # drop points a cell needs to be a drop, where their rays cross the floor
min_suspect_points: 8          # unmasked no-reading pixels crossing the floor in a cell with no floor seen: suspect
infinite_poles: true           # false only for ablation: invalid depth then raises no pole
pole_min_block_px: 3           # a pole needs a 3 x 3 block of invalid pixels (glossy floors' drop-out raises none; the paper: 1)
grid:                          # ground frame: x forward, y left, origin under the camera
  cell_size_m: 0.0625          # rho (the paper: 0.125; the local map needs the finer cell, README)
  x_min_m: 0.0
  x_max_m: 5.0
  y_min_m: -2.5
  y_max_m: 2.5
plane_file: ground_plane.yaml  # from poleguard_calibrate, relative to this file
plane_from_bus: false          # also take GROUND_PLANE from the bus (signed with the bus key); with plane_file "" wait for one
plane_limits:                  # every plane, from the file or the bus, must lie within these (else refused)
  expected_up: [0.0, -1.0, 0.0]  # camera frame (y down): a forward-looking camera
  max_tilt_deg: 40.0           # normal within this of expected_up (a floor tilted 60 deg or upside down is no floor)
  min_camera_height_m: 0.10
  max_camera_height_m: 2.50
key_file: ""                   # bus key for plane_from_bus; "" = $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key
auth_window_s: 1.0             # a plane signed longer ago than this is refused (a replay)
clock_skew_s: 0.1
lcm_url: ""                    # "" uses LCM_DEFAULT_URL
depth_lcm_url: ""              # DEPTH from a bus of its own (the simulator's depth_lcm_url); "" = lcm_url
status_period_s: 1.0
