# datasets: readers of the bundled robotics logs into plain records (no DDS).
ddslam_add_library(ddslam_datasets SOURCES src/carmen.cpp PUBLIC_DEPS ddslam_grid PRIVATE_DEPS ZLIB::ZLIB)

if(BUILD_TESTING)
  ddslam_add_gtest(datasets_test SOURCES test/carmen_test.cpp DEPS ddslam_datasets LABELS unit)
endif()
