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
  landmark_sensor:
    range_max_m: 4.0
    fov_rad: 2.0
    range_sigma_m: 0.05
    bearing_sigma_rad: 0.02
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
