# aruco defaults (every key; units in the names). docs/aruco.md explains the detector and the
# noise model.
aruco:
  input: raw                          # raw: sensor_msgs/Image on image_topic; compressed: CompressedImage
  image_topic: /camera/image_raw
  compressed_topic: /camera/image_raw/compressed
  camera_info_topic: /camera/camera_info
  calibration_file: ""                # a ROS camera_info YAML or OpenCV YAML instead of camera_info
  output_topic: /landmarks
  markers_topic: /aruco/markers
  status_topic: /aruco/status
  debug_image: false                  # an annotated frame on debug_image_topic
  debug_image_topic: /aruco/debug_image
  base_frame: base_link
  mount_from_tf_static: true          # the image frame's mount from /tf_static, when it is there
  camera_mount: [0.0, 0.0, 0.2, 0.0]  # else: x_m, y_m, z_m, yaw_rad of a level camera on base_frame
  dictionary: DICT_6X6_250            # an OpenCV name (DICT_4X4_50 ... DICT_APRILTAG_36h11) or a dictionary file FILE.yml
  marker_size_m: 0.25                 # side of the black square
  marker_sizes_m: {}                  # per-id sides, e.g. {"23": 0.1}
  max_range_m: 10.0                   # farther sightings are not published
  calibration_wait_s: 2.0             # frames before the first camera_info wait this long (wall clock)
  mount_wait_s: 2.0                   # frames wait this long for their frame's /tf_static chain, then camera_mount
  detector:
    fast: true                        # one adaptive-threshold window instead of OpenCV's three (docs/aruco.md)
    fast_threshold_window_px: 13
    subpixel_refinement: true
    low_contrast_recovery: true       # dim frames: a second pass after CLAHE
    low_contrast_stddev: 30.0
    small_marker_upscale: true        # undecoded candidates: again in a crop of their own, upscaled when small
    small_marker_side_px: 24.0
    max_upscaled_candidates: 4
    roi_tracking: true                # markers of the last frames, missing now: searched around their last place
    track_frames: 5
  noise:                              # sigma_range = r^2 / (f s) * corner_sigma / sqrt 2; sigma_bearing = corner_sigma / (2 f)
    corner_sigma_px: 0.5
    min_range_sigma_m: 0.01
    min_bearing_sigma_rad: 0.003
