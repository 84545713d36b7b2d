# The live graph on a robot: the lidar driver publishes /scan_raw, the odometry source /odom_raw
# (or wheel input, see config/odometry.yaml); these processes turn them into a map.
#   ddslam launch bringup/robot.yaml [--set slam.backend=fastslam] [--set vendor=fastdds]
# Crashed processes are restarted (three times, backoff from 0.5 s); if one stays down, the graph stops.
# Keep the map: --set map_server.save_prefix=/path/map (saved at shutdown and on `ddslam map save`).
name: robot
arguments:
  slam.backend: tinyslam          # tinyslam | fastslam
  vendor: cyclonedds
  domain_id: "0"
env:
  DDSLAM_DDS_VENDOR: $(vendor)
  DDSLAM_DOMAIN_ID: $(domain_id)
processes:
  - name: lidar_ingest
    executable: lidar_ingest
    config: [config/lidar_ingest.yaml]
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
  - name: map_server
    executable: map_server
    config: [config/map_server.yaml]
    respawn: true
