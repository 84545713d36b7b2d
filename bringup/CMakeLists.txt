# bringup: launch graphs (*.yaml) and the launcher library behind `ddslam launch` and `ddslam run`.
ddslam_add_library(ddslam_launcher SOURCES launcher/src/graph.cpp launcher/src/supervisor.cpp
                   PRIVATE_DEPS yaml-cpp Threads::Threads)
target_include_directories(ddslam_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/launcher/include)
