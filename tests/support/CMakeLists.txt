# The tests' shared helpers, in one place: temp files (header only), the synthetic laser world the
# SLAM cores' tests and benchmarks scan, and the child processes of the integration tests.
add_library(ddslam_test_files INTERFACE)
target_include_directories(ddslam_test_files INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
ddslam_add_library(ddslam_synthetic_world SOURCES synthetic_world.cpp INCLUDE_DIR . PUBLIC_DEPS ddslam_tinyslam)
if(BUILD_TESTING)
  add_library(ddslam_test_support STATIC child_process.cpp)
  target_include_directories(ddslam_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  ddslam_set_warnings(ddslam_test_support)
endif()
if(BUILD_TESTING)
  # A recording's messages to a ROS 1 bag (the ROS 1 bag tests hand it to python3-rosbag).
  ddslam_add_executable(ddslam_ros1_export SOURCES ros1_export.cpp DEPS ddslam_rosbag)
endif()
