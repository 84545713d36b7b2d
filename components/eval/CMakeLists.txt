# eval: trajectory I/O and accuracy metrics (no DDS).
ddslam_add_library(ddslam_eval SOURCES src/trajectory.cpp src/relations.cpp PUBLIC_DEPS ddslam_grid)

if(BUILD_TESTING)
  ddslam_add_gtest(eval_test SOURCES test/relations_test.cpp DEPS ddslam_eval LABELS unit)
endif()
