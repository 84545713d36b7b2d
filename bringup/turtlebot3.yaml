# The graph on a TurtleBot3 running its stock ROS 2 bringup (`ros2 launch turtlebot3_bringup
# robot.launch.py`): ddslam reads the robot's own topics and frames and publishes none of them.
#   ddslam launch bringup/turtlebot3.yaml [--set slam.backend=fastslam] [--set vendor=fastdds]
# Read: /scan (the LDS driver, best effort, frame base_scan), /odom (turtlebot3_node, odom ->
# base_footprint), /tf_static (robot_state_publisher: base_footprint -> base_link -> base_scan, the
# laser mount). Published: /ddslam/scan (lidar_ingest's cleaned scan), /pose, /tf map -> odom only,
# /map, /trajectory, /slam/status. Not published: /scan, /odom, /tf odom -> base_footprint,
# /tf_static (the robot's nodes own them). Discovery, checkpoints and restarts as in robot.yaml.
name: turtlebot3
arguments:
  slam.backend: tinyslam          # tinyslam | fastslam (fastslam needs /landmarks: the aruco process)
  slam.resume_from: ""            # a checkpoint directory to continue mapping from ("": a new session)
  lidar.timing: lds01_ros2        # the LDS-01's ROS 2 driver (config/lidar_timing/; declared: as its messages say)
  ns: ""                          # the robot's namespace: robot2 puts its topics under /robot2/, its frames robot2/... (docs/multi_robot.md)
  vendor: cyclonedds
  state_dir: .ddslam              # checkpoints (two robots launched in one directory: one each; relative: to the launch's working directory)
env:
  DDSLAM_DDS_VENDOR: $(vendor)
  DDSLAM_NAMESPACE: $(ns)
processes:
  - name: lidar_ingest
    executable: lidar_ingest
    config: [config/lidar_ingest.yaml, config/lidar_timing/$(lidar.timing).yaml]
    respawn: true
    set:
      lidar_ingest.input_topic: scan
      lidar_ingest.output_topic: ddslam/scan
      lidar_ingest.base_frame: base_footprint
      lidar_ingest.publish_mount: "false"      # robot_state_publisher owns /tf_static
  - name: slam
    executable: $(slam.backend)
    config: [config/$(slam.backend).yaml]
    reads: [$(slam.backend)]
    respawn: true
    set:
      $(slam.backend).scan_topic: ddslam/scan
      $(slam.backend).odom_topic: odom             # turtlebot3_node's wheel odometry, used as it is
      $(slam.backend).base_frame: base_footprint
      $(slam.backend).odom_frame: odom
      $(slam.backend).checkpoint.dir: $(state_dir)/checkpoint
      $(slam.backend).resume.from: $(slam.resume_from)
    respawn_set:
      $(slam.backend).resume.from: $(state_dir)/checkpoint
      $(slam.backend).resume.mode: respawn
  - name: map_server
    executable: map_server
    config: [config/map_server.yaml]
    respawn: true
  - name: bridge                  # Foxglove: ws://ROBOT:8765; a browser: http://ROBOT:8765/ (docs/ros2.md)
    executable: bridge
    config: [config/bridge.yaml]
    respawn: true
