# fastslam: what differs from the declared defaults (components/fastslam/src/config_keys.cpp and
# components/fastslam/node/node_config.cpp; `ddslam config list fastslam` lists every key with its
# default, unit, range and meaning; docs/configuration.md has the table).
# The defaults are the paper's (30 particles, alphas 0.00008 0.00008 0.00001 0.00001, Q diagonal
# 0.7); on MRCLAM Dataset 6 robot 1 they leave the filter to dead reckoning. The values below are
# tuned on that data (docs/fastslam.md has the evidence).
fastslam:
  particles: 100
  alphas: [0.3, 0.3, 0.05, 0.05]    # sample_motion_model_odometry: rot<-rot, rot<-trans, trans<-trans, trans<-rot
  range_variance_m2: 0.01           # Q
  bearing_variance_rad2: 0.003
  use_observation_covariance: true  # a sighting's own covariance (aruco sends one) instead of Q
  observation_variance_floor: 0.1   # ... but at least this times Q (measured: docs/aruco.md)
