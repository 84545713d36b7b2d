# tinyslam defaults (every key; units in the names). Layer overrides with --config or --set.
tinyslam:
  scan_topic: /scan
  odom_topic: /odom
  map_frame: map
  odom_frame: odom
  base_frame: base_link
  laser_mount: [0.0, 0.0, 0.0]     # x m, y m, yaw rad of the laser on base_link
  use_tf_static_mount: true         # base_link -> scan frame from /tf_static (lidar_ingest) wins over laser_mount
  mount_wait_s: 2.0                 # ... the first scans wait this long (wall clock) for it, then use laser_mount
  map_publish_period_s: 5.0         # data time between /map and /trajectory publications
  trajectory_publish_max_poses: 5000  # /trajectory thinned to this many poses while running; every pose at shutdown; 0: all
  process_every_scan: false         # true for lossless replay; false: newest scan only when behind
  odom_wait_s: 0.5                  # live: wall-clock seconds a scan waits for odometry covering its stamp
  jump_back_s: 1.0                  # a stream (scans, odometry) stepping back more than this restarted
  jump_ahead_s: 30.0                # a sample this far ahead of both streams is an outlier
  odom_max_speed_mps: 5.0           # an odometry jump faster than this (+0.5 m): its source restarted (0: off)
  deskew: true                      # scans with a time_increment: beams moved to the stamp by the odometry of the sweep
  checkpoint:
    dir: ""                         # write DIR/tinyslam.ckpt at every /map, every period_s and at shutdown ("": off)
    period_s: 5.0                   # wall-clock seconds between checkpoints while scans come in
  resume:
    from: ""                        # DIR of a checkpoint to continue ("": a new session)
    mode: session                   # session: start at the saved last pose | respawn: odometry kept running
  map:
    resolution_m: 0.1
    growable: true
    initial_size_m: 20.0
    cell_model: modified            # modified (paper Eq. 2) or base (original tinySLAM)
    occupied_value: 0.95
    free_value: 0.01
    hole_width_m: 0.2               # base model: obstacle blurring width
    occupancy_estimator: false      # dynamic occupancy estimator (paper section III-C)
    insert_quality: 0.9             # scan inserted at the odometry pose
    refined_insert_quality: 0.6     # scan inserted at a pose the matcher corrected
    unknown_match_value: 0.0        # what a never-observed cell scores in the matcher
    no_return_free_range_m: 0.0     # +Inf beams clear free space this far (0: off)
  matcher:
    sigma_xy_m: 0.1
    sigma_yaw_rad: 0.05
    max_iterations: 800
    max_failed_attempts: 40
    max_narrowings: 5
    narrowing_factor: 0.5
    match_beams: 270                # about this many beams scored in the narrowest search
    coarse_match_beams: 90          # ... and in the wider searches before it
    seed: 1
    odometry_prior_xy_per_m2: 1.0   # objective = score - this * d_xy^2 - yaw term, from the odometry pose
    odometry_prior_yaw_per_rad2: 0.3
    coarse_yaw_window_rad: 0.6      # joint yaw x (x, y) sweep before the walk (both windows 0: off)
    coarse_yaw_step_rad: 0.035
    coarse_xy_window_m: 0.2
    coarse_xy_step_m: 0.1
    coarse_sweep_beams: 60          # the sweep scores about this many beams, evenly spread
  odometry_fusion:                  # weigh the match against odometry by the scan's curvature (docs/tinyslam.md)
    enabled: true
    score_temperature: 0.004        # information = -(score curvature) / this: smaller trusts the match more
    curvature_step_cells: 3.0       # central differences of the score over this x/y step ...
    curvature_step_rad: 0.05        # ... and this yaw step
    xy_sigma_min_m: 0.001           # odometry step: sigma_xy = min + per_m * d + per_rad * |dyaw|
    xy_sigma_per_m: 0.05
    xy_sigma_per_rad: 0.02
    yaw_sigma_min_rad: 0.0005       # ... sigma_yaw = min + per_m * d + per_rad * |dyaw|
    yaw_sigma_per_m: 0.02
    yaw_sigma_per_rad: 0.05
    disagreement_scale: 2.0         # odometry this many sigmas from the match gets half its weight
    noise_scale_initial: 1.0        # the sigmas' scale (on the variances) is learned from the disagreements:
    judging_information_ratio: 0.3  # ... in directions where the match has this fraction of odometry's information
    noise_increase_rate: 0.2        # ... quickly up (odometry worse than assumed)
    noise_decrease_rate: 0.02       # ... slowly down (0 and 0: fixed)
    noise_scale_min: 0.01           # ... within these bounds
    noise_scale_max: 100.0
