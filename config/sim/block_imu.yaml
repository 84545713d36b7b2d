# The block (block.yaml) with the IMU of room_imu.yaml: a drifting MEMS gyro at 100 Hz, 3 s still at
# the start. Every other key is block.yaml's (`extends`).
#   ddslam run config/sim/block_imu.yaml --no-odometry            (the gyro and no wheels)
extends: block.yaml
simulation:
  robot:
    still_at_start_s: 3.0
  imu:
    rate_hz: 100.0
    gyro_sigma_radps: 0.003
    gyro_bias_radps: 0.015
    gyro_bias_walk_radps_per_sqrt_s: 0.0001
    accel_sigma_mps2: 0.05
