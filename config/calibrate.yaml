# poleguard_calibrate. Every key is optional; these are the defaults.
frames: 30                     # DEPTH frames to capture
timeout_s: 10.0
lcm_url: ""
key_file: ""                   # bus key for --publish; "" = $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key
region_top_fraction: 0.5       # fit points from the image rows below this fraction of the height
point_stride: 2
max_points: 150000
mask_dilation_px: 1            # pixels without reading at calibration, grown by this, raise no poles
min_depth_m: 0.3
max_depth_m: 10.0
fit:
  expected_up: [0.0, -1.0, 0.0]  # camera frame (y down): a forward-looking camera
  max_tilt_deg: 40.0
  inlier_band_m: 0.03
  below_floor_margin_m: 0.10
  ransac_iterations: 300
  seed: 1
  min_camera_height_m: 0.10
  max_camera_height_m: 2.50
  min_inlier_ratio: 0.10
  max_rms_residual_m: 0.02
  min_inliers: 500
