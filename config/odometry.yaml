# odometry defaults (every key; units in the names).
odometry:
  input: passthrough          # passthrough: the upstream Odometry's pose; velocity: its twist integrated
  input_topic: /odom_raw
  output_topic: /odom
  odom_frame: odom
  base_frame: base_link
  pose_covariance_diagonal: [0.01, 0.01, 1.0e6, 1.0e6, 1.0e6, 0.0025]
  twist_covariance_diagonal: [0.01, 0.01, 1.0e6, 1.0e6, 1.0e6, 0.0025]
  publish_tf: true
