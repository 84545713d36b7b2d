# eval: trajectory and landmark I/O, accuracy metrics and the laser mount's calibration (no DDS).
find_package(Eigen3 REQUIRED NO_MODULE)
ddslam_add_library(ddslam_eval SOURCES src/data_lines.cpp src/trajectory.cpp src/relations.cpp src/alignment.cpp
                   src/trajectory_metrics.cpp src/landmarks.cpp src/scan_consistency.cpp src/mount_calibration.cpp src/published_results.cpp
                   PUBLIC_DEPS ddslam_grid PRIVATE_DEPS Eigen3::Eigen)

if(BUILD_TESTING)
  ddslam_add_gtest(eval_test SOURCES test/relations_test.cpp test/metrics_test.cpp test/scan_consistency_test.cpp test/mount_calibration_test.cpp DEPS ddslam_eval LABELS unit)
endif()
