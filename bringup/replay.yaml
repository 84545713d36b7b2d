# The replay graph: a dataset through the same processes a robot runs (bringup/robot.yaml), with
# the replay process in place of the drivers. Swap the SLAM backend with one key:
#   ddslam launch bringup/replay.yaml --set slam.backend=fastslam --set dataset=LOG
# `ddslam run` launches this graph losslessly and collects the results.
name: replay
arguments:
  dataset: tests/data/carmen/intel.clf.gz
  slam.backend: tinyslam          # tinyslam | fastslam
  camera: "true"                  # false: no aruco process (ddslam run: a dataset without camera frames)
  slam.mode: mapping              # mapping | localization (tinyslam: on map_server.load_map_yaml's map; fastslam: on fastslam.localization.landmark_map)
  replay.rate: "1"                # 1 = real time; lossless = as fast as the slowest subscriber
  replay.robot: "1"               # which robot of a multi-robot dataset (MRCLAM)
  replay.wait_for: all            # topics whose subscribers the replay waits for (all, or /a,/b)
  replay.bad_lines: stop          # stop | skip (and count) malformed dataset lines
  replay.scan_topic: auto         # rosbag2 recordings: the LaserScan topic (auto: /scan_raw, /scan, by type)
  replay.odom_topic: auto         # rosbag2 recordings: the Odometry topic (auto: by type, else /tf)
  replay.image_topic: auto        # rosbag2 recordings: the camera topic (auto: Image, else CompressedImage)
  replay.wait_subscribers: "-1"   # subscribers each waited-for topic needs first (-1: 1 when lossless)
  replay.withhold_odometry: "false"  # true: the dataset's odometry is not sent (ddslam run --no-odometry)
  replay.withhold_imu: "false"    # true: the dataset's IMU samples are not sent (ddslam run --no-imu)
  replay.laser_mount: dataset     # CARMEN / CoreSLAM logs: X,Y,YAW of the laser on base_link in place of the log's (ddslam eval mount)
  lidar.timing: auto              # the scans' beam timing: auto (the LDS-01 driver's when its scans are declared as it declares them) | declared | lds01_ros2 (config/lidar_timing/)
  ns: ""                          # the robot's namespace: robot2 puts its topics under /robot2/, its frames robot2/... (docs/multi_robot.md)
  vendor: cyclonedds              # DDS vendor of every process
  domain_id: "0"
sigint_timeout_s: 120             # a backend stopped at the end of the data finishes and publishes its results
env:
  DDSLAM_DDS_VENDOR: $(vendor)
  DDSLAM_NAMESPACE: $(ns)
  DDSLAM_DOMAIN_ID: $(domain_id)
processes:
  - name: lidar_ingest
    executable: lidar_ingest
    config: [config/lidar_ingest.yaml, config/lidar_timing/$(lidar.timing).yaml]
    set:
      lidar_ingest.publish_mount: "false"   # the replay publishes the dataset's own laser mount
  - name: odometry
    executable: odometry
    config: [config/odometry.yaml]
  - name: aruco                   # camera frames (simulated worlds with a camera, image folders) -> /landmarks
    if: $(camera)
    executable: aruco
    config: [config/aruco.yaml]
  - name: slam
    executable: $(slam.backend)
    config: [config/$(slam.backend).yaml]
    reads: [$(slam.backend)]
    set:
      $(slam.backend).mode: $(slam.mode)
  - name: map_server
    executable: map_server
    config: [config/map_server.yaml]
  - name: replay
    executable: replay
    reads: [replay]
    set:
      replay.dataset: $(dataset)
      replay.rate: $(replay.rate)
      replay.robot: $(replay.robot)
      replay.wait_for: $(replay.wait_for)
      replay.bad_lines: $(replay.bad_lines)
      replay.scan_topic: $(replay.scan_topic)
      replay.odom_topic: $(replay.odom_topic)
      replay.image_topic: $(replay.image_topic)
      replay.wait_subscribers: $(replay.wait_subscribers)
      replay.laser_mount: $(replay.laser_mount)
      replay.withhold_odometry: $(replay.withhold_odometry)
      replay.withhold_imu: $(replay.withhold_imu)
      replay.quiet: "true"
    required: false               # it ends with the dataset; the graph keeps running
    requires: [lidar_ingest, odometry, aruco, slam, map_server]
