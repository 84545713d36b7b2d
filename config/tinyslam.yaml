# tinyslam defaults (every key; units in the names). Layer overrides with --config or --set.
tinyslam:
  scan_topic: /scan
  odom_topic: /odom
  map_frame: map
  odom_frame: odom
  base_frame: base_link
  laser_mount: [0.0, 0.0, 0.0]     # x m, y m, yaw rad of the laser on base_link
  map_publish_period_s: 5.0         # data time between /map and /trajectory publications
  process_every_scan: false         # true for lossless replay; false: newest scan only when behind
  odom_wait_s: 0.5                  # live: drop waiting scans when odometry lags this far behind
  map:
    resolution_m: 0.05
    growable: true
    initial_size_m: 20.0
    cell_model: modified            # modified (paper Eq. 2) or base (original tinySLAM)
    occupied_value: 0.95
    free_value: 0.01
    hole_width_m: 0.2               # base model: obstacle blurring width
    occupancy_estimator: false      # dynamic occupancy estimator (paper section III-C)
    insert_quality: 0.9             # scan inserted at the odometry pose
    refined_insert_quality: 0.6     # scan inserted at a pose the matcher corrected
    no_return_free_range_m: 0.0     # +Inf beams clear free space this far (0: off)
  matcher:
    sigma_xy_m: 0.1
    sigma_yaw_rad: 0.05
    max_iterations: 800
    max_failed_attempts: 40
    max_narrowings: 5
    narrowing_factor: 0.5
    beam_stride: 1                  # beams scored in the final, narrowest search
    coarse_beam_stride: 1           # beams scored in the wider searches before it (>1: faster, less robust)
    seed: 1
    coarse_yaw_window_rad: 0.0      # optional sweep of yaw offsets before the walk (0: off)
    coarse_yaw_step_rad: 0.0175
    coarse_xy_window_m: 0.0         # then a grid of x/y offsets at the best yaw (0: off)
    coarse_xy_step_m: 0.05
