# map_merge: several robots' maps into one. The core (landmark maps aligned by the landmarks they
# share, then fused; grids aligned by whole-map matching, then overlaid; no DDS) and the process
# that merges the robots' live maps over DDS.
find_package(Eigen3 REQUIRED NO_MODULE)
ddslam_add_library(ddslam_map_merge SOURCES src/landmark_merge.cpp src/grid_merge.cpp src/robot_sightings.cpp PUBLIC_DEPS ddslam_grid
                   PRIVATE_DEPS ddslam_tinyslam Eigen3::Eigen)
# The process's declared keys (also listed by `ddslam config`).
ddslam_add_library(ddslam_map_merge_node_config SOURCES node/node_config.cpp INCLUDE_DIR node
                   PUBLIC_DEPS ddslam_map_merge ddslam_runtime)
ddslam_add_executable(map_merge SOURCES node/main.cpp node/map_merge_node.cpp node/map_merge_node_grids.cpp
                      node/map_merge_node_sightings.cpp
                      DEPS ddslam_map_merge_node_config ddslam_runtime ddslam_msg_conversions)

if(BUILD_TESTING)
  ddslam_add_gtest(map_merge_test SOURCES test/landmark_merge_test.cpp test/grid_merge_test.cpp
                   test/robot_sightings_test.cpp DEPS ddslam_map_merge LABELS unit)
endif()
