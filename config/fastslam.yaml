# fastslam defaults (every key; units in the names). Layer overrides with --config or --set.
# Q and the alphas are tuned on MRCLAM Dataset 6 robot 1 (docs/fastslam.md has the evidence);
# the paper's values (30 particles, alphas 0.00008 0.00008 0.00001 0.00001, Q diagonal 0.7) leave
# the filter to dead reckoning on that data.
fastslam:
  odom_topic: /odom
  landmarks_topic: /landmarks
  map_frame: map
  odom_frame: odom
  base_frame: base_link
  process_every_message: false      # true for lossless replay: strict merge of /odom and /landmarks by stamp
  merge_wait_s: 0.5                 # live: a stream waits at most this (data time) for the other
  landmark_map_period_s: 1.0        # data time between /landmark_map and marker publications
  particles_period_s: 0.5           # data time between /particles publications
  trajectory_period_s: 30.0         # data time between /trajectory publications (the whole path; and at shutdown)
  ellipse_sigmas: 2.0               # covariance ellipses in the markers
  particles: 100
  alphas: [0.3, 0.3, 0.05, 0.05]    # sample_motion_model_odometry: rot<-rot, rot<-trans, trans<-trans, trans<-rot
  range_variance_m2: 0.01           # Q
  bearing_variance_rad2: 0.003
  initial_landmark_variance_m2: 0.0 # floor of a new landmark's variance per axis
  outlier_gate_mahalanobis2: 0.0    # 0: off
  resample_threshold: 0.5           # resample when Neff < this * particles
  seed: 1
