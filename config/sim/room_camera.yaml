# The room of config/sim/room.yaml seen through a camera: the same walls and robot, and 18 ArUco
# markers (DICT_6X6_250, 0.25 m) on the walls, rendered by the simulated camera in place of the
# direct landmark sensor. The whole camera path through real processes:
#   ddslam run config/sim/room_camera.yaml --backend fastslam
# = replay (rendered frames) -> aruco -> fastslam (+ laser -> per-particle grid) -> map_server.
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
  camera:                                  # a pinhole camera on the robot (datasets/simulator.hpp)
    enabled: true
    rate_hz: 5.0
    width_px: 640
    height_px: 480
    fx_px: 400.0                           # 77 degrees across
    fy_px: 400.0
    cx_px: 319.5
    cy_px: 239.5
    mount: [0.05, 0.0, 0.0]                # on the robot: x m, y m, yaw rad
    height_m: 0.25                         # optical centre above the floor
    exposure_s: 0.01
    brightness: 1.0
    noise_sigma: 2.0
    motion_blur: true
    colour: false                          # mono8 frames
  markers:
    size_m: 0.25
    dictionary: DICT_6X6_250
    height_m: 0.25
    max_view_angle_rad: 1.3
    wall_height_m: 1.0
  landmarks:                               # id: [x m, y m, facing rad] (a marker on a wall)
    "6": [2.0, 0.01, 1.5708]
    "7": [5.5, 0.01, 1.5708]
    "8": [9.99, 2.5, 3.1416]
    "9": [9.99, 6.5, 3.1416]
    "10": [8.0, 7.99, -1.5708]
    "11": [5.5, 7.99, -1.5708]
    "12": [2.0, 7.99, -1.5708]
    "13": [0.01, 5.5, 0.0]
    "14": [0.01, 2.0, 0.0]
    "15": [4.19, 5.0, 3.1416]
    "16": [4.21, 6.0, 0.0]
    "17": [7.25, 2.49, -1.5708]
    "18": [8.0, 4.79, -1.5708]
    "19": [8.5, 4.81, 1.5708]
    "20": [0.01, 7.0, 0.0]
    "21": [4.19, 3.5, 3.1416]
    "22": [4.21, 3.5, 0.0]
    "23": [7.51, 2.75, 0.0]
