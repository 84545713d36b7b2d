# camera defaults (every key; units in the names). docs/camera.md describes the sources.
camera:
  source: ""                          # device:/dev/video0 | video:FILE | folder:DIR (required)
  width_px: 0                         # devices: requested size (0: the device's default)
  height_px: 0
  fps: 0.0                            # devices: requested rate; folders: their rate (0: 10 Hz)
  pixel_format: ""                    # devices: V4L2 fourcc (MJPG, YUYV); "" : the device's default
  stamps_file: ""                     # folders: one stamp (s) per image, or "NAME STAMP" lines
  loop: false                         # files: start again at the end
  playback_rate: 1.0                  # files: 1 = their own rate
  use_file_stamps: false              # files: stamp by their own clock (else the system clock)
  exit_at_end: true                   # files: the process ends after the last frame
  reconnect_period_s: 1.0             # devices: retry period after a failure
  calibration_file: ""                # ROS camera_info YAML or OpenCV YAML; "" : uncalibrated camera_info
  frame_id: camera_optical_frame
  camera_frame: camera_link
  base_frame: base_link
  publish_mount: true                 # base_frame -> camera_frame -> frame_id on /tf_static
  mount: [0.0, 0.0, 0.2, 0.0]         # x_m, y_m, z_m, yaw_rad of camera_frame on base_frame
  encoding: bgr8                      # bgr8 | mono8
  publish_raw: true
  publish_compressed: false
  jpeg_quality: 90
  image_topic: /camera/image_raw
  compressed_topic: /camera/image_raw/compressed
  camera_info_topic: /camera/camera_info
