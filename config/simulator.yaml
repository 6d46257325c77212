# poleguard_simulator. Every key is optional; these are the defaults.
robot:                         # a P3-AT-sized robot with a Kinect at its front
  length_m: 0.5
  width_m: 0.5
  height_m: 0.48               # with the sensor; it passes under anything higher
  sensor_forward_m: 0.22       # from the robot's centre
  sensor_height_m: 0.45
  sensor_pitch_deg: 15.0       # looking down
  max_linear_mps: 1.2
  max_angular_radps: 5.24      # the P3-AT's 300 deg/s
  linear_accel_mps2: 1.0
  linear_decel_mps2: 1.5
  angular_accel_radps2: 6.0
  odometry_linear_noise: 0.02  # BASE_STATE (without base_driver): each step's motion times 1 + N(0, this)
  odometry_angular_noise: 0.05
  odometry_angular_drift_radps: 0.005  # and a slow turn while it moves
sensor:                        # Kinect v1 (shared/KINECT.md)
  intrinsics: [594.2, 591.0, 339.3, 242.7]
  format: raw_11bit            # or millimetres
  min_range_m: 0.45
  max_range_m: 8.0
  noise_per_metre_squared: 0.0014   # sigma_z = k z^2
  projector_offset_m: 0.075    # along the camera's x (to its right); its shadows lie left of edges
  grazing_min_cos: 0.1         # no return from surfaces seen more edge-on (about 84 deg)
  thin_radius_m: 0.01          # thinner cylinders are thin structures...
  thin_dropout: 0.5            # ...of which this share of pixels drop out
  render_threads: 1            # the same frames with any number (2 gained nothing on this 2-core VM)
frame_rate_hz: 30.0
compress_depth: false          # zstd on DEPTH
lockstep_republish_s: 1.0      # lockstep: send a frame again when its command has not come
lockstep_give_up_s: 60.0       # lockstep: give up (exit 3) after this long without a command
command_timeout_s: 0.2         # the robot stops when commands stop this long (base_driver's timeout)
lcm_url: ""
depth_lcm_url: ""              # DEPTH on a bus of its own (another port), for the detector alone; "" = lcm_url
key_file: ""                   # bus key VELOCITY_COMMAND must be signed with when the simulator is the base; "" = $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key
status_period_s: 1.0
