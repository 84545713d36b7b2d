# The live graph on a robot: the lidar driver publishes /scan_raw, the odometry source /odom_raw
# (or wheel input, see config/odometry.yaml); these processes turn them into a map.
#   ddslam launch bringup/robot.yaml [--set slam.backend=fastslam] [--set vendor=fastdds]
# Localize on a saved map instead of mapping (tinyslam; rviz2 "2D Pose Estimate" sets the pose):
#   ddslam launch bringup/robot.yaml --set slam.mode=localization --set map_server.load_map_yaml=MAP.yaml
# Discovery is ROS 2's default (dds.discovery: lan, the network with multicast) for these processes
# and the ddslam CLI alike, so `ddslam topic echo /pose` or `ros2 topic echo /map` on the robot or a
# laptop sees the topics; ROS_DOMAIN_ID, ROS_LOCALHOST_ONLY and ROS_AUTOMATIC_DISCOVERY_RANGE are
# honoured (--set dds.domain_id=N too).
# Crashed processes are restarted (three times, backoff from 0.5 s; if one stays down, the graph
# stops). The SLAM backend checkpoints to $(state_dir)/checkpoint and a restarted one resumes from
# it: same map, pose continued by odometry. Continue a saved session: --set slam.resume_from=DIR.
# Keep the map: --set map_server.save_prefix=/path/map (saved at shutdown and on `ddslam map save`).
name: robot
arguments:
  slam.backend: tinyslam          # tinyslam | fastslam
  slam.mode: mapping              # mapping | localization (tinyslam: on map_server.load_map_yaml's map; fastslam: on fastslam.localization.landmark_map)
  slam.resume_from: ""            # a checkpoint directory to continue mapping from ("": a new session)
  lidar.timing: auto              # a topic source's beam timing: auto (the LDS-01 driver's when its scans are declared as it declares them) | declared | lds01_ros2 (config/lidar_timing/)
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
  - name: odometry
    executable: odometry
    config: [config/odometry.yaml]
    respawn: true
  - name: slam
    executable: $(slam.backend)
    config: [config/$(slam.backend).yaml]
    reads: [$(slam.backend)]
    respawn: true
    set:
      $(slam.backend).checkpoint.dir: $(state_dir)/checkpoint
      $(slam.backend).resume.from: $(slam.resume_from)
      $(slam.backend).mode: $(slam.mode)
    respawn_set:                  # a restart continues this run from its newest checkpoint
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
