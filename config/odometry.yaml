# odometry defaults (every key; units in the names).
odometry:
  # auto: the first input to arrive decides (/joint_states: wheel_ticks; an /odom_raw whose pose
  # covariance[0] is -1, "not provided": velocity; any other /odom_raw: passthrough);
  # passthrough: /odom_raw's pose; velocity: its twist integrated; wheel_ticks: /joint_states
  input: auto
  input_topic: /odom_raw
  joint_states_topic: /joint_states
  output_topic: /odom
  odom_frame: odom
  base_frame: base_link
  pose_covariance_diagonal: [0.01, 0.01, 1.0e6, 1.0e6, 1.0e6, 0.0025]
  twist_covariance_diagonal: [0.01, 0.01, 1.0e6, 1.0e6, 1.0e6, 0.0025]
  publish_tf: true
  wheels:                     # wheel_ticks input: a differential drive (defaults: the CoreSLAM exp2.dat robot)
    left_joint: wheel_left_joint
    right_joint: wheel_right_joint
    position_unit: ticks      # ticks: raw encoder counts (whole numbers); rad: wheel angles
    ticks_per_turn: 2000.0
    wheel_radius_m: 0.077
    axle_length_m: 0.33
    counter_bits: 32          # the counters wrap at 2^bits
