# map_server: keeps the newest map, republishes it latched, saves/loads nav2 map files (grid/map_io).
ddslam_add_executable(map_server SOURCES node/main.cpp node/node_config.cpp node/map_server_node.cpp DEPS ddslam_runtime ddslam_msg_conversions ddslam_map_io)
