# lidar_ingest defaults (every key; units in the names).
lidar_ingest:
  source: topic               # topic (input_topic) | lds01:DEVICE (a TurtleBot3 LDS-01) | scip2:DEVICE (a Hokuyo URG)
  serial_baud: 230400         # a serial source's baud rate (the LDS-01's; a URG on USB ignores it, on RS-232 it is 19200..115200)
  scip2:                      # the URG's geometry and the steps asked for (defaults: URG-04LX)
    first_step: 44
    last_step: 725
    front_step: 384
    steps_per_turn: 1024
    scan_period_s: 0.1
    range_min_m: 0.02         # shorter values are error codes
    range_max_m: 5.6
  reconnect_period_s: 1.0     # an absent or unplugged serial device is retried this often
  input_topic: /scan_raw
  output_topic: /scan
  frame_id: ""                # empty: keep the driver's frame id (a serial source: "laser")
  base_frame: base_link
  publish_mount: true         # publish base_frame -> the scan's frame on /tf_static (false: another node does)
  mount: [0.0, 0.0, 0.0]      # x m, y m, yaw rad of the laser on base_link
  # Beams pointing between these directions (wrapped to -pi..pi, whatever the scan's start angle or
  # direction) are kept; the defaults, just beyond +-pi, keep every beam of any layout.
  crop_angle_min_rad: -3.15
  crop_angle_max_rad: 3.15
  downsample: 1               # keep every n-th beam
  clip_max_range_m: 0.0       # > 0: returns beyond become +Inf
  # A topic source's beam timing where the driver's message says it wrong, rewritten into the ROS
  # convention before the filter (lidar_ingest/beam_timing.hpp; config/lidar_timing/ holds the
  # profiles the graphs' lidar.timing argument picks: declared, lds01_ros2, auto).
  beam_timing:
    driver: declared            # declared: the keys below | lds01_ros2: the TurtleBot3 LDS-01's ROS 2 driver | auto: that driver when a scan is declared as it declares them
    sweep_s: 0.0                # > 0: first beam to last takes this long, whatever time_increment says
    reverse_chronological: false  # the array runs backwards in time (its last beam was measured first)
    stamped_at_last_beam: false   # the stamp is the last beam's time, not the first's
