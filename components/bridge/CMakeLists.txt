# bridge: a Foxglove WebSocket server (own HTTP + RFC 6455 server on poll) and the process that feeds
# it the graph's topics, with the built-in web view (web/, embedded).
ddslam_add_library(ddslam_bridge SOURCES src/sha1.cpp src/websocket_server.cpp src/foxglove_server.cpp
                   PRIVATE_DEPS yaml-cpp Threads::Threads)
ddslam_add_embedded_files(ddslam_bridge_web WebFiles ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html
                          ${CMAKE_CURRENT_SOURCE_DIR}/web/ddslam_view.js)
# The process's declared keys (also listed by `ddslam config`).
ddslam_add_library(ddslam_bridge_node_config SOURCES node/node_config.cpp INCLUDE_DIR node PUBLIC_DEPS ddslam_runtime)
ddslam_add_executable(bridge SOURCES node/main.cpp node/bridge_node.cpp
                      DEPS ddslam_bridge_node_config ddslam_runtime ddslam_bridge ddslam_bridge_web)

if(BUILD_TESTING)
  ddslam_add_gtest(bridge_test SOURCES test/websocket_test.cpp DEPS ddslam_bridge yaml-cpp LABELS unit)
endif()
