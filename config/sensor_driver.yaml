# poleguard_sensor_driver. Every key is optional; these are the defaults (Kinect v1).
device_index: 0
device_serial: ""              # set: open the Kinect with this camera serial instead of by index
format: raw_11bit              # raw_11bit, or millimetres (converted by the raw_inverse_depth_* fit)
compression: none              # none, or zstd for links that cannot carry 18 MB/s
intrinsics:                    # the depth (IR) camera
  fx: 594.2
  fy: 591.0
  cx: 339.3
  cy: 242.7
raw_inverse_depth_slope: -0.0030711016   # 1/z = slope * raw + offset (z in metres)
raw_inverse_depth_offset: 3.3309495161
# tilt_deg: 0                  # set the tilt motor at start (-27 .. 27); unset leaves it
led: green                     # keep, off, green, red, yellow, blink_green, blink_red_yellow
read_accelerometer: true
retry_s: 1.0                   # no device, or it went away: try again this often
frame_timeout_s: 2.0           # no frame for this long: reported as stalled
lcm_url: ""
