# fastslam: FastSLAM 1.0 and 2.0, known or maximum-likelihood correspondences (core, no DDS).
find_package(Eigen3 REQUIRED NO_MODULE)
ddslam_add_library(ddslam_fastslam SOURCES src/landmark_map.cpp src/models.cpp src/resampling.cpp src/fast_slam.cpp
                   src/event_merger.cpp src/ellipse.cpp src/particle_grid.cpp src/config_keys.cpp
                           src/landmark_keys.cpp src/proposal.cpp src/association.cpp src/particle_update.cpp
                   PUBLIC_DEPS ddslam_grid ddslam_keys Eigen3::Eigen)
# The process's configuration, shared with the offline tool (tools/bench/fastslam_offline.cpp).
ddslam_add_library(ddslam_fastslam_node_config SOURCES node/node_config.cpp node/checkpoint.cpp INCLUDE_DIR node
                   PUBLIC_DEPS ddslam_fastslam ddslam_runtime ddslam_checkpoint)
ddslam_add_executable(fastslam SOURCES node/main.cpp node/fastslam_node.cpp
                      DEPS ddslam_fastslam_node_config ddslam_runtime ddslam_msg_conversions ddslam_trajectory_record
                           ddslam_eval)

if(BUILD_TESTING)
  ddslam_add_gtest(fastslam_test SOURCES test/landmark_map_test.cpp test/models_test.cpp test/resampling_test.cpp
                   test/fast_slam_test.cpp test/event_merger_test.cpp test/particle_grid_test.cpp
                   test/landmark_keys_test.cpp test/proposal_test.cpp test/association_test.cpp
                   DEPS ddslam_fastslam ddslam_synthetic_world LABELS unit)
  ddslam_add_gtest(fastslam_checkpoint_test SOURCES test/checkpoint_test.cpp DEPS ddslam_fastslam_node_config LABELS unit)
  ddslam_add_gtest(fastslam_node_config_test SOURCES test/node_config_test.cpp DEPS ddslam_fastslam_node_config
                   LABELS unit)
endif()
if(BUILD_BENCHMARKS)
  ddslam_add_executable(fastslam_update_bench SOURCES bench/update_bench.cpp DEPS ddslam_fastslam benchmark::benchmark)
endif()
