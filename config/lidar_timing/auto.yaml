# The LDS-01 ROS 2 driver's timing (lds01_ros2.yaml) for scans declared as that driver declares
# them (360 beams of 1 degree from 0, range_max 3.5 m, scan_time 0, time_increment under 0.1 ms:
# lidar_ingest/beam_timing.hpp, DeclaredAsTheLds01Ros2Driver), said once in the log; any other
# scan keeps the timing its message declares. The replay and robot graphs' default.
lidar_ingest:
  beam_timing:
    driver: auto
