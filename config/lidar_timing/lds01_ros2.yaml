# The TurtleBot3's LDS-01 as its ROS 2 driver (hls_lfcd_lds_driver) publishes it: stamped once the
# turn has been read, the array filled backwards (ranges[359 - k] holds the k-th beam measured), one
# turn in 0.2 s (300 rpm) whatever time_increment says (2.99e-5 s with scan_time 0 in the versions
# that compute it from the raw motor speed). lidar_ingest rewrites each scan into the ROS convention
# (lidar_ingest/beam_timing.hpp: Lds01Ros2DriverTiming, a 0.1994 s sweep), so tinyslam deskews it.
lidar_ingest:
  beam_timing:
    driver: lds01_ros2
