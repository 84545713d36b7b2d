# fastslam: FastSLAM 1.0 with known correspondences (core, no DDS).
find_package(Eigen3 REQUIRED NO_MODULE)
ddslam_add_library(ddslam_fastslam SOURCES src/landmark_map.cpp src/models.cpp src/resampling.cpp src/fast_slam.cpp
                   src/event_merger.cpp src/ellipse.cpp PUBLIC_DEPS ddslam_grid Eigen3::Eigen)
ddslam_add_executable(fastslam SOURCES node/main.cpp node/node_config.cpp
                      DEPS ddslam_fastslam ddslam_runtime ddslam_msg_conversions)

if(BUILD_TESTING)
  ddslam_add_gtest(fastslam_test SOURCES test/landmark_map_test.cpp test/models_test.cpp test/resampling_test.cpp
                   test/fast_slam_test.cpp test/event_merger_test.cpp DEPS ddslam_fastslam LABELS unit)
endif()
if(BUILD_BENCHMARKS)
  ddslam_add_executable(fastslam_update_bench SOURCES bench/update_bench.cpp DEPS ddslam_fastslam benchmark::benchmark)
endif()
