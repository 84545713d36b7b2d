# lidar_ingest: every key is at its declared default, so this layer sets nothing. The keys are declared
# once, in components/lidar_ingest/node/node_config.cpp:
# `ddslam config list lidar_ingest` lists them with defaults, units, ranges and meaning,
# `ddslam config explain lidar_ingest.KEY` one of them; docs/configuration.md has the table (docs/components.md; config/lidar_timing/ holds the beam timing
# profiles the graphs' lidar.timing argument picks).
# Put what a deployment changes here (only what differs from the defaults), or layer a file of
# your own with --config FILE, or --set lidar_ingest.KEY=VALUE.
