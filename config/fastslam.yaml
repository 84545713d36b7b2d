# fastslam defaults (every key; units in the names). Layer overrides with --config or --set.
# Q and the alphas are tuned on MRCLAM Dataset 6 robot 1 (docs/fastslam.md has the evidence);
# the paper's values (30 particles, alphas 0.00008 0.00008 0.00001 0.00001, Q diagonal 0.7) leave
# the filter to dead reckoning on that data.
fastslam:
  mode: mapping                     # mapping | localization (on localization.landmark_map, never changing it; docs/fastslam.md)
  localization:
    landmark_map: ""                # id,x_m,y_m CSV (the landmarks.csv of ddslam run) or MRCLAM's Landmark_Groundtruth.dat
    landmark_sigma_m: 0.05          # each loaded landmark's position sigma per axis (the files give none)
    initial_pose: []                # [x m, y m, yaw rad] in map_frame; []: global localization over the map
    initial_sigma_xy_m: 0.1         # ... particles spread around it with these sigmas
    initial_sigma_yaw_rad: 0.1
    global_margin_m: 2.0            # global: particles over the landmarks' bounding box grown by this, any heading
    converged_sigma_m: 0.5          # /slam/status says tracking once the particles' position sigma is under this (else lost)
    initial_pose_topic: /initialpose  # geometry_msgs/PoseWithCovarianceStamped (rviz2 "2D Pose Estimate"): particles re-seeded around it
    relocalise_mahalanobis2: 25.0   # a sighting this many squared sigmas from every particle's prediction ...
    relocalise_after_sets: 3        # ... in this many observation sets in a row: particles drawn anew on it (0 above: off)
  odom_topic: /odom
  landmarks_topic: /landmarks
  scan_topic: /scan                 # read only with the grid enabled
  laser_mount: [0.0, 0.0, 0.0]      # x m, y m, yaw rad on base_link when /tf_static does not give it
  use_tf_static_mount: true
  map_frame: map
  odom_frame: odom
  base_frame: base_link
  process_every_message: false      # true for lossless replay: strict merge of /odom and /landmarks by stamp
  merge_wait_s: 0.5                 # live: an event waits at most this (wall-clock s) for the other streams
  jump_back_s: 1.0                  # a stream stepping back more than this restarted
  odom_max_speed_mps: 5.0           # an odometry jump faster than this (+0.5 m): its source restarted (0: off)
  landmark_map_period_s: 1.0        # data time between /landmark_map and marker publications
  particles_period_s: 0.5           # data time between /particles publications
  trajectory_period_s: 30.0         # data time between /trajectory publications (and at shutdown)
  trajectory_publish_max_poses: 5000  # /trajectory thinned to this many poses while running; every pose at shutdown; 0: all
  ellipse_sigmas: 2.0               # covariance ellipses in the markers
  map_period_s: 5.0                 # data time between /map publications (grid enabled)
  checkpoint:
    dir: ""                         # write DIR/fastslam.ckpt every period_s, with every /map and at shutdown ("": off)
    period_s: 5.0                   # wall-clock seconds between checkpoints while data comes in
  resume:
    from: ""                        # DIR of a checkpoint to continue ("": a new session)
    mode: session                   # session: start at the saved particles, odometry anchored anew | respawn: odometry kept running
  particles: 100
  alphas: [0.3, 0.3, 0.05, 0.05]    # sample_motion_model_odometry: rot<-rot, rot<-trans, trans<-trans, trans<-rot
  range_variance_m2: 0.01           # Q
  bearing_variance_rad2: 0.003
  use_observation_covariance: true  # a sighting's own covariance (aruco sends one) instead of Q; off: Q for all
  observation_variance_floor: 0.1   # ... but at least this times Q (measured: docs/aruco.md)
  initial_landmark_variance_m2: 0.0 # floor of a new landmark's variance per axis
  outlier_gate_mahalanobis2: 0.0    # 0: off
  resample_threshold: 0.5           # resample when Neff < this * particles
  seed: 1
  grid:                             # the per-particle occupancy grid (paper section III-D); /map is the best particle's
    enabled: false                  # needs /scan; `ddslam run` enables it for datasets with scans and landmarks
    resolution_m: 0.05
    size_m: 40.0                    # a square centred on the map origin
    log_odds_hit: 0.85
    log_odds_miss: -0.4
    log_odds_limit: 5.0
    occupied_half_life_s: 120.0     # occupied evidence halves over this much data time; 0: no decay
    behind_hit_depth_m: 0.3         # cells this far beyond a hit are behind it ...
    behind_hit_reset_count: 300     # ... and become unknown after this many such observations
    beams: 90                       # beams of each scan used
    update_every_n_scans: 1
