# odometry: every key is at its declared default, so this layer sets nothing. The keys are declared
# once, in components/odometry/node/node_config.cpp:
# `ddslam config list odometry` lists them with defaults, units, ranges and meaning,
# `ddslam config explain odometry.KEY` one of them; docs/configuration.md has the table (docs/components.md).
# Put what a deployment changes here (only what differs from the defaults), or layer a file of
# your own with --config FILE, or --set odometry.KEY=VALUE.
