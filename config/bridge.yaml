# bridge: every key is at its declared default, so this layer sets nothing. The keys are declared
# once, in components/bridge/node/node_config.cpp:
# `ddslam config list bridge` lists them with defaults, units, ranges and meaning,
# `ddslam config explain bridge.KEY` one of them; docs/configuration.md has the table (docs/ros2.md).
# Put what a deployment changes here (only what differs from the defaults), or layer a file of
# your own with --config FILE, or --set bridge.KEY=VALUE.
