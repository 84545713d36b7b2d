# A simulated world: a corridor 2 m wide around a 10 m x 6 m block (a floor's ring of offices), with a
# recess and a pillar so that no two corners look alike, driven around twice. Every stretch of the
# corridor sees a corner ahead or behind within the laser's 8 m, so the scans constrain every
# direction; the laser has a real one's faults (noise growing with range, returns lost at range and
# on dark walls, spikes). The scans-alone figures (docs/tinyslam.md) use it with the room.
#   ddslam run config/sim/block.yaml                  (with the wheels' odometry)
#   ddslam run config/sim/block.yaml --no-odometry    (scans alone)
simulation:
  seed: 1
  duration_s: 260.0
  odometry_rate_hz: 20.0
  scan_rate_hz: 5.0
  landmark_rate_hz: 5.0
  robot:
    start: [1.0, 1.0, 0.0]                 # x m, y m, yaw rad in the world
    waypoints: [13.0, 1.0, 13.0, 9.0, 1.0, 9.0, 1.0, 1.0, 13.0, 1.0, 13.0, 9.0, 1.0, 9.0, 1.0, 1.0]
    speed_mps: 0.4
    turn_rate_radps: 0.8
    waypoint_tolerance_m: 0.15
    linear_noise_relative: 0.05            # per-step v and omega scaled by 1 + N(0, this)
    angular_noise_relative: 0.05
    angular_bias_rad_per_m: 0.01           # heading drift per metre driven
  laser:
    mount: [0.1, 0.0, 0.0]                 # on the robot: x m, y m, yaw rad
    beams: 360
    fov_rad: 6.2657                        # 359 degrees
    range_max_m: 8.0
    range_sigma_m: 0.01
    range_sigma_per_m: 0.004               # sigma = range_sigma_m + this * range
    dropout_at_range_max: 0.3              # chance of no return, growing with range to this at range_max
    dark_surface_dropout_max: 0.3          # each wall segment: a chance of no return drawn in [0, this]
    spike_probability: 0.005               # a return replaced by a uniform range
  landmark_sensor:
    range_max_m: 3.0
    fov_rad: 1.2
    range_sigma_m: 0.05
    bearing_sigma_rad: 0.02
  walls:                                   # polylines: x, y pairs
    outer: [0.0, 0.0, 9.0, 0.0, 9.0, 0.4, 9.4, 0.4, 9.4, 0.0, 14.0, 0.0, 14.0, 10.0, 6.5, 10.0, 6.5, 10.6,
            5.0, 10.6, 5.0, 10.0, 0.0, 10.0, 0.0, 0.0]     # a pillar on the south wall, a recess in the north
    block: [2.0, 2.0, 12.0, 2.0, 12.0, 8.0, 2.0, 8.0, 2.0, 2.0]
