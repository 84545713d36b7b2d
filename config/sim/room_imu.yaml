# The room (room.yaml) with an IMU on the base, as a TurtleBot3 carries one next to its wheels: a MEMS
# gyro with an uncalibrated bias that drifts, sampled at 100 Hz; the robot stands 3 s before it drives
# (where the gyro's bias is learned). Every other key is room.yaml's (`extends`).
#   ddslam run config/sim/room_imu.yaml                          (wheels + gyro: odometry.imu.use rate)
#   ddslam run config/sim/room_imu.yaml --no-imu                 (the wheels alone)
#   ddslam run config/sim/room_imu.yaml --no-odometry            (the gyro and no wheels: motion.source imu)
#   ddslam run config/sim/room_imu.yaml --no-odometry --no-imu   (scans alone)
extends: room.yaml
simulation:
  robot:
    still_at_start_s: 3.0                  # stands still this long before it drives
    pause_at_waypoint_s: 0.0               # and this long at each waypoint
  imu:
    rate_hz: 100.0                         # 0: no IMU
    gyro_sigma_radps: 0.003                # white noise per sample
    gyro_bias_radps: 0.015                 # the bias at the start (0.9 deg/s, an uncalibrated MEMS gyro)
    gyro_bias_walk_radps_per_sqrt_s: 0.0001  # the bias's random walk
    accel_sigma_mps2: 0.05
    orientation: false                     # true: also a yaw, as an IMU with its own filter reports (it drifts with the bias)
