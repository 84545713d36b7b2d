# tinyslam defaults (every key; units in the names). Layer overrides with --config or --set.
tinyslam:
  mode: mapping                     # mapping | localization (track on a fixed map, see localization: below)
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
  loop_closure:                     # submaps + pose graph in a background thread (docs/tinyslam.md)
    local_front_end: true           # match scans against local submaps of the last scans, not the global grid
    local_submap_scans: 200         # ... a local submap is full after this many scans
    local_submap_travel_m: 20.0     # ... or this much travel (two overlap: the next starts at half)
    local_submap_min_scans: 3       # ... and is matched once it holds this many (before: the global grid)
    enabled: true
    node_min_travel_m: 0.2          # a scan becomes a graph node after this much travel ...
    node_min_turn_rad: 0.2          # ... or turn since the last node
    submap_nodes: 30                # a submap is frozen after this many nodes ...
    submap_max_travel_m: 6.0        # ... or this much travel
    max_range_m: 15.0               # returns beyond this are left out of submaps and searches
    search_every_nodes: 2           # a closure search every this many nodes
    max_submaps_per_search: 3       # ... against the nearest frozen submaps
    search_reach_m: 4.0             # ... with a node within the window + this of the estimate
    skip_recent_nodes: 60           # ... not holding one of the last this many nodes
    window_sigmas: 5.0              # search window: this many sigmas of the odometry's drift since the last closure (also the acceptance gate)
    window_m: 1.0                   # ... at least +- this in x and y,
    window_max_m: 5.0               # ... at most this
    window_min_rad: 0.1             # ... and in yaw at least +- this,
    window_rad: 0.5                 # ... at most this
    search_beams: 120               # about this many returns scored
    min_score: 0.5                  # a match scoring less is no closure
    pyramid_depth: 6                # max-pooled levels (the coarsest block 2^(depth-1) cells)
    pyramid_cache: 8                # pyramids of frozen submaps kept built
    verify_m: 0.3                   # accepted when the implied pose agrees with the graph's within these,
    verify_rad: 0.1                 # ... or within window_sigmas (Mahalanobis) of the drift since the last closure,
    verify_nodes: 20                # ... or the implied relative pose with another closure's found within this many nodes
    step_sigma_xy_m: 0.01           # consecutive nodes: sigma = this + per_m * distance
    step_sigma_xy_per_m: 0.02
    step_sigma_yaw_rad: 0.005
    step_sigma_yaw_per_m: 0.01
    submap_sigma_xy_m: 0.02         # a submap's tie to each of its nodes
    submap_sigma_yaw_rad: 0.005
    closure_score_temperature: 0.01 # closure information = score curvature / this ...
    closure_curvature_step_m: 0.2   # ... by central differences over these steps
    closure_curvature_step_rad: 0.05
    closure_sigma_xy_m: 0.02        # ... capped at these sigmas
    closure_sigma_yaw_rad: 0.005
    optimize_every_nodes: 10        # at most one optimisation per this many nodes
    optimize_every_fraction: 0.05   # ... lossless replay: or per this fraction of the graph's nodes, if more (keeps a long run linear)
    live_optimisation_duty: 0.3     # ... live: or when waiting since the last keeps optimising to this share of the back end's time
    apply_lag_nodes: 10             # lossless replay: a correction found at node n lands at node n + this
    map_rebuild: auto               # /map rebuilt after an optimisation from: submaps (frozen cells at their poses) | nodes (every node's scan) | auto (submaps with the local front end, nodes when the front end matches the rebuilt map)
  localization:                     # mode: localization (docs/tinyslam.md): the map is never changed, no checkpoints
    map_yaml: ""                    # a nav2 map.yaml to localize on ("": the map on map_topic, e.g. map_server's)
    map_topic: /map                 # ... latched (map_server.load_map_yaml publishes it)
    initial_pose: []                # [x m, y m, yaw rad] in map_frame; []: searched over the whole map at the first scan
    initial_pose_topic: /initialpose  # geometry_msgs/PoseWithCovarianceStamped (rviz2 "2D Pose Estimate", nav2)
    map_blur_sigma_cells: 1.5       # occupied cells spread over their neighbours with this sigma (a likelihood field); 0: as loaded
    lost_score: 0.3                 # a match below this ...
    lost_score_ratio: 0.75          # ... or below this fraction of the good matches' running mean is poor
    lost_after_scans: 5             # poor matches in a row: lost (no pose), and searched over the whole map
    relocalise_min_score: 0.55      # a relocalisation search must score this (branch and bound)
    confirm_scans: 5                # good matches in a row after a search: relocalised -> tracking
    initial_window_m: 1.0           # an initial pose is searched within max(this, 3 sigma) ...
    initial_window_rad: 0.5         # ... and max(this, 3 sigma) in yaw
    initial_window_max_m: 5.0       # ... at most this
    initial_pose_score_ratio: 0.9   # the pose matched from the initial pose wins unless the search's fits better than 1/this
    poor_match_search: true         # a match under lost_score is searched again within the initial window of the odometry's prediction
    hypotheses: 12                  # a whole-map search keeps up to this many poses (1: its best, at once) ...
    hypothesis_separation_m: 1.0    # ... no two within this ...
    hypothesis_separation_rad: 0.5  # ... and this of each other ...
    hypothesis_score_ratio: 0.9     # ... each tracked: dropped when its mean score is under this fraction of the best's ...
    hypothesis_min_scans: 1         # ... from this many scans on (1: at the search); lost until one is left
    search_beams: 180               # returns scored by a search
    pyramid_depth: 7                # max-pooled levels over the map (depth x cells x 4 bytes)
    max_map_cells: 16777216         # a larger map is refused (match grid + pyramid: 34 bytes per cell)
