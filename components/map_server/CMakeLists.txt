# map_server: keeps the newest map, republishes it latched, saves/loads nav2 map files (grid/map_io).
# The process's declared keys (also listed by `ddslam config`).
ddslam_add_library(ddslam_map_server_node_config SOURCES node/node_config.cpp INCLUDE_DIR node PUBLIC_DEPS ddslam_runtime ddslam_map_io)
ddslam_add_executable(map_server SOURCES node/main.cpp node/map_server_node.cpp DEPS ddslam_map_server_node_config ddslam_runtime ddslam_msg_conversions ddslam_map_io)
