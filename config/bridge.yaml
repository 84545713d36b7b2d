# bridge defaults (every key; units in the names). Foxglove / Lichtblick: open ws://ROBOT:8765;
# any browser: http://ROBOT:8765/ (docs/ros2.md).
bridge:
  address: 0.0.0.0          # IPv4 address to listen on (127.0.0.1: this machine only)
  port: 8765                # the Foxglove WebSocket and the web view (0: any free port, logged)
  name: ddslam              # serverInfo name shown by Foxglove
  topics: []                # topics to offer ([]: every ROS topic of a type ddslam has an IDL for)
  max_clients: 16
  queue_messages: 256       # per client: beyond this the oldest messages are dropped (counted)
  queue_megabytes: 64.0     # per client, likewise
  web_page: true            # serve the built-in view at http://ROBOT:8765/
  discovery_period_s: 0.5   # how often new topics are looked for
