# tinyslam: the core (no DDS, no YAML) and the process.
find_package(Eigen3 REQUIRED NO_MODULE)
ddslam_add_library(ddslam_tinyslam
  SOURCES src/config.cpp src/scan.cpp src/scan_inserter.cpp src/scan_matcher.cpp src/tiny_slam.cpp src/odometry_buffer.cpp src/scan_pairing.cpp src/deskew.cpp
          src/odometry_fusion.cpp src/correlative_matcher.cpp src/loop_closure.cpp src/drift_covariance.cpp src/scan_tracking.cpp src/motion_prediction.cpp src/localization.cpp src/local_submaps.cpp
  PUBLIC_DEPS ddslam_grid ddslam_keys ddslam_posegraph ddslam_odometry Eigen3::Eigen Threads::Threads)

if(BUILD_TESTING)
  ddslam_add_gtest(tinyslam_test SOURCES test/scan_matcher_test.cpp
                   test/scan_inserter_test.cpp test/tiny_slam_test.cpp test/odometry_buffer_test.cpp test/scan_pairing_test.cpp test/deskew_test.cpp test/motion_prediction_test.cpp
                   test/odometry_fusion_test.cpp test/drift_covariance_test.cpp test/correlative_matcher_test.cpp test/loop_closure_test.cpp test/localization_test.cpp test/local_submaps_test.cpp DEPS ddslam_tinyslam ddslam_synthetic_world LABELS unit)
endif()

# The process's configuration reader, shared with tools/bench/tinyslam_offline.
ddslam_add_library(ddslam_tinyslam_node_config SOURCES node/node_config.cpp node/checkpoint.cpp INCLUDE_DIR node
                   PUBLIC_DEPS ddslam_tinyslam ddslam_runtime ddslam_checkpoint)

if(BUILD_TESTING)
  ddslam_add_gtest(tinyslam_checkpoint_test SOURCES test/checkpoint_test.cpp DEPS ddslam_tinyslam_node_config LABELS unit)
  ddslam_add_gtest(tinyslam_node_config_test SOURCES test/node_config_test.cpp DEPS ddslam_tinyslam_node_config LABELS unit)
endif()

ddslam_add_executable(tinyslam SOURCES node/main.cpp node/tinyslam_node.cpp node/tinyslam_node_localization.cpp
                      DEPS ddslam_tinyslam_node_config ddslam_runtime ddslam_msg_conversions ddslam_trajectory_record
                           ddslam_duration_summary)

if(BUILD_BENCHMARKS)
  ddslam_add_executable(tinyslam_scan_update_bench SOURCES bench/scan_update_bench.cpp
                        DEPS ddslam_tinyslam ddslam_synthetic_world benchmark::benchmark)
  ddslam_add_executable(tinyslam_checkpoint_bench SOURCES bench/checkpoint_bench.cpp
                        DEPS ddslam_tinyslam_node_config benchmark::benchmark)
endif()
