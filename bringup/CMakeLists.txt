# bringup: launch graphs (*.yaml) and the launcher library behind `ddslam launch` and `ddslam run`.
ddslam_add_library(ddslam_launcher SOURCES launcher/src/graph.cpp launcher/src/supervisor.cpp launcher/src/config_check.cpp
                   PRIVATE_DEPS yaml-cpp Threads::Threads)
target_include_directories(ddslam_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/launcher/include)

if(BUILD_TESTING)
  ddslam_add_gtest(launcher_graph_test SOURCES launcher/test/graph_test.cpp DEPS ddslam_launcher LABELS unit)
  target_compile_definitions(launcher_graph_test PRIVATE DDSLAM_SOURCE_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}"
                             DDSLAM_BIN_DIR_FOR_TESTS="${PROJECT_BINARY_DIR}/bin")
  add_dependencies(launcher_graph_test tinyslam fastslam lidar_ingest odometry map_server camera aruco ddslam)
endif()
