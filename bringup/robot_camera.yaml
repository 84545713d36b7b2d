# The live graph on a robot with a camera and ArUco markers (the FastSLAM paper's TurtleBot3): the
# robot graph (bringup/robot.yaml: lidar_ingest, odometry, SLAM, map_server) plus the camera driver
# and the aruco detector, with fastslam mapping the markers and its per-particle grid from the laser.
#   ddslam launch bringup/robot_camera.yaml --set camera.calibration=FILE [--set camera.source=device:/dev/video0]
# camera.source: device:/dev/videoN (V4L2), video:FILE or folder:DIR (docs/camera.md). The camera's
# mount goes out on /tf_static (base_link -> camera_link -> camera_optical_frame); set it with
# --set camera.mount="[x, y, z, yaw]". Markers: --set aruco.dictionary=..., aruco.marker_size_m=...
name: robot_camera
arguments:
  slam.resume_from: ""
  ns: ""                          # the robot's namespace: robot2 puts its topics under /robot2/, its frames robot2/... (docs/multi_robot.md)
  vendor: cyclonedds
  state_dir: .ddslam
  camera.source: device:/dev/video0
  camera.calibration: ""          # ROS camera_info YAML or OpenCV YAML (required for ranges)
  camera.mount: "[0.064, 0.0, 0.12, 0.0]"   # TurtleBot3 Waffle Pi: x_m, y_m, z_m, yaw_rad on base_link
  aruco.dictionary: DICT_6X6_250
  aruco.marker_size_m: "0.1"
env:
  DDSLAM_DDS_VENDOR: $(vendor)
  DDSLAM_NAMESPACE: $(ns)
processes:
  - name: lidar_ingest
    executable: lidar_ingest
    config: [config/lidar_ingest.yaml]
    respawn: true
  - name: odometry
    executable: odometry
    config: [config/odometry.yaml]
    respawn: true
  - name: camera
    executable: camera
    config: [config/camera.yaml]
    respawn: true
    set:
      camera.source: $(camera.source)
      camera.calibration_file: $(camera.calibration)
      camera.mount: $(camera.mount)
  - name: aruco
    executable: aruco
    config: [config/aruco.yaml]
    respawn: true
    set:
      aruco.dictionary: $(aruco.dictionary)
      aruco.marker_size_m: $(aruco.marker_size_m)
  - name: slam                    # fastslam: the markers' backend (bringup/robot.yaml runs tinyslam on the laser alone)
    executable: fastslam
    config: [config/fastslam.yaml]
    reads: [fastslam]
    respawn: true
    set:
      fastslam.grid.enabled: "true"   # the per-particle grid from the laser: /map
      fastslam.checkpoint.dir: $(state_dir)/checkpoint
      fastslam.resume.from: $(slam.resume_from)
    respawn_set:
      fastslam.resume.from: $(state_dir)/checkpoint
      fastslam.resume.mode: respawn
  - name: map_server
    executable: map_server
    config: [config/map_server.yaml]
    respawn: true
  - name: bridge                  # Foxglove: ws://ROBOT:8765; a browser: http://ROBOT:8765/ (docs/ros2.md)
    executable: bridge
    config: [config/bridge.yaml]
    respawn: true
