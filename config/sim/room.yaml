# A simulated world (the micro-simulator, datasets/simulator.hpp; every key listed): a 10 m x 8 m
# room with two inner walls and a pillar, 12 point landmarks (ArUco-marker-like, ids 6-17), and a
# robot driving a figure through it twice. Run it like a dataset:
#   ddslam run config/sim/room.yaml --backend fastslam     (landmarks + the per-particle grid)
#   ddslam run config/sim/room.yaml                        (tinySLAM on the laser alone)
simulation:
  seed: 1
  duration_s: 150.0
  odometry_rate_hz: 20.0
  scan_rate_hz: 5.0
  landmark_rate_hz: 5.0
  robot:
    start: [1.5, 1.5, 0.0]                 # x m, y m, yaw rad in the world
    waypoints: [8.5, 1.5, 8.5, 6.5, 5.5, 6.5, 5.5, 3.5, 1.5, 3.5, 1.5, 6.5, 3.0, 6.5, 3.0, 1.5]
    speed_mps: 0.4
    turn_rate_radps: 0.8
    waypoint_tolerance_m: 0.15
    linear_noise_relative: 0.05            # per-step v and omega scaled by 1 + N(0, this)
    angular_noise_relative: 0.05
    angular_bias_rad_per_m: 0.03           # heading drift per metre driven
  laser:
    mount: [0.1, 0.0, 0.0]                 # on the robot: x m, y m, yaw rad
    beams: 360
    fov_rad: 6.2657                        # 359 degrees
    range_max_m: 8.0
    range_sigma_m: 0.01
    sweep_s: 0.0                           # first beam to last (a spinning lidar: 1 / scan rate); 0: all at the stamp
    # A real laser's imperfections (docs/simulator.md; config/sim/ring_corridor.yaml sets them as an
    # LDS-01 reads), here at their defaults, the ideal laser:
    # angle_min_rad: 0.0                   # the first beam's angle (absent: the fov centred ahead)
    range_min_m: 0.05
    range_sigma_per_m: 0.0                 # sigma = range_sigma_m + this * range
    no_return_is_zero: false               # no return reads 0 (an LDS-01), else +Inf
    dropout_at_range_max: 0.0              # chance of no return, growing with range to this at range_max
    dark_surface_dropout_max: 0.0          # each wall segment: a chance of no return drawn in [0, this]
    spike_probability: 0.0                 # a return replaced by a uniform range
    declared_time_increment_s: -1.0        # what the message declares (< 0: the true sweep's)
    # A multi-ring laser (config/sim/room_cloud.yaml), off at its default:
    # cloud_rings: 0                       # > 0: each scan also as an organised cloud of this many rings on /points
    # cloud_lowest_deg: -15.0              # the lowest ring's elevation
    # cloud_ring_step_deg: 2.0             # between rings
    # cloud_height_m: 0.4                  # the laser above the floor
    # wall_height_m: 2.5                   # rings passing over a wall see nothing
  landmark_sensor:
    range_max_m: 4.0
    fov_rad: 2.0
    range_sigma_m: 0.05
    bearing_sigma_rad: 0.02
    # The ids it reads (config/sim/association_*.yaml), off at their defaults:
    # reported_id: -1                      # >= 0: every sighting carries this id
    # misread_probability: 0.0             # a sighting's id replaced by another landmark's
    # id_aliases: {"18": 7}                # landmark: the id its marker carries
  # landmark_moves: {"7": [75.0, 6.0, 2.3]}  # id: [at_s, x_m, y_m] a landmark is carried to
  walls:                                   # polylines: x, y pairs
    outer: [0.0, 0.0, 10.0, 0.0, 10.0, 8.0, 0.0, 8.0, 0.0, 0.0]
    middle: [4.2, 2.5, 4.2, 8.0]
    right: [6.5, 4.8, 10.0, 4.8]
    pillar: [7.0, 2.5, 7.5, 2.5, 7.5, 3.0, 7.0, 3.0, 7.0, 2.5]
  landmarks:                               # id: [x m, y m]
    "6": [0.5, 0.5]
    "7": [5.0, 0.4]
    "8": [9.5, 0.5]
    "9": [9.6, 4.0]
    "10": [9.5, 7.5]
    "11": [6.0, 7.6]
    "12": [3.7, 7.5]
    "13": [0.4, 7.5]
    "14": [0.4, 4.0]
    "15": [3.7, 4.5]
    "16": [4.7, 5.0]
    "17": [7.25, 3.5]
