# datasets: readers of the bundled robotics logs into plain records (no DDS).
ddslam_add_library(ddslam_datasets SOURCES src/carmen.cpp src/coreslam.cpp src/dataset.cpp src/dead_reckoning.cpp src/mrclam.cpp src/simulator.cpp src/stamp_order.cpp src/synthetic_clock.cpp src/relations_file.cpp PUBLIC_DEPS ddslam_grid
                   PRIVATE_DEPS ZLIB::ZLIB ddslam_odometry ddslam_config)

if(BUILD_TESTING)
  ddslam_add_gtest(datasets_test SOURCES test/carmen_test.cpp test/coreslam_test.cpp test/mrclam_test.cpp
                   test/simulator_test.cpp test/stamp_order_test.cpp test/synthetic_clock_test.cpp test/relations_file_test.cpp DEPS ddslam_test_files ddslam_datasets ddslam_config LABELS unit)
endif()
