# map_server: every key is at its declared default, so this layer sets nothing. The keys are declared
# once, in components/map_server/node/node_config.cpp:
# `ddslam config list map_server` lists them with defaults, units, ranges and meaning,
# `ddslam config explain map_server.KEY` one of them; docs/configuration.md has the table (docs/map_server.md).
# Put what a deployment changes here (only what differs from the defaults), or layer a file of
# your own with --config FILE, or --set map_server.KEY=VALUE.
