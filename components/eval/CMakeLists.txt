# eval: trajectory and landmark I/O and accuracy metrics (no DDS).
ddslam_add_library(ddslam_eval SOURCES src/trajectory.cpp src/relations.cpp src/alignment.cpp
                   src/trajectory_metrics.cpp src/landmarks.cpp src/scan_consistency.cpp PUBLIC_DEPS ddslam_grid)

if(BUILD_TESTING)
  ddslam_add_gtest(eval_test SOURCES test/relations_test.cpp test/metrics_test.cpp test/scan_consistency_test.cpp DEPS ddslam_eval LABELS unit)
endif()
