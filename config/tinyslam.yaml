# tinyslam: every key is at its declared default, so this layer sets nothing. The keys are declared
# once, in components/tinyslam/src/config.cpp (the core) and components/tinyslam/node/node_config.cpp:
# `ddslam config list tinyslam` lists them with defaults, units, ranges and meaning,
# `ddslam config explain tinyslam.KEY` one of them; docs/configuration.md has the table (docs/tinyslam.md).
# Put what a deployment changes here (only what differs from the defaults), or layer a file of
# your own with --config FILE, or --set tinyslam.KEY=VALUE.
