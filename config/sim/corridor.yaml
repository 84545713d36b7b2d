# A simulated world: a featureless corridor 40 m long and 2 m wide, closed at both ends, driven end to
# end and back twice. Only the far ends constrain a scan along the corridor, and with an 8 m laser they
# are out of range for most of the way: a matcher can slide along the corridor where the odometry does
# not. Run it like a dataset:
#   ddslam run config/sim/corridor.yaml
simulation:
  seed: 1
  duration_s: 420.0
  odometry_rate_hz: 20.0
  scan_rate_hz: 5.0
  landmark_rate_hz: 5.0
  robot:
    start: [1.0, 1.0, 0.0]                 # x m, y m, yaw rad in the world
    waypoints: [39.0, 1.0, 1.0, 1.0]
    speed_mps: 0.4
    turn_rate_radps: 0.8
    waypoint_tolerance_m: 0.15
    linear_noise_relative: 0.02            # per-step v and omega scaled by 1 + N(0, this)
    angular_noise_relative: 0.02
    angular_bias_rad_per_m: 0.005          # heading drift per metre driven
  laser:
    mount: [0.1, 0.0, 0.0]                 # on the robot: x m, y m, yaw rad
    beams: 360
    fov_rad: 6.2657                        # 359 degrees
    range_max_m: 8.0
    range_sigma_m: 0.01
  landmark_sensor:
    range_max_m: 3.0
    fov_rad: 1.2
    range_sigma_m: 0.05
    bearing_sigma_rad: 0.02
  walls:                                   # polylines: x, y pairs
    outer: [0.0, 0.0, 40.0, 0.0, 40.0, 2.0, 0.0, 2.0, 0.0, 0.0]
