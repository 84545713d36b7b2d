# runtime: what every process runs on, above transport: the process skeleton (the dds section, the
# layers, signals, exit codes), the one node shape, message <-> core conversions, the static mounts
# and the backends' trajectory record. Below it: components/common and components/transport.
ddslam_add_library(ddslam_runtime SOURCES src/component.cpp PUBLIC_DEPS ddslam_config ddslam_log ddslam_transport ddslam_grid)
# Message <-> core conversions shared by the nodes.
ddslam_add_library(ddslam_msg_conversions SOURCES src/msg_conversions.cpp src/static_mounts.cpp
                   PUBLIC_DEPS ddslam_msgs ddslam_grid ddslam_map_io ddslam_log ddslam_transport)
# The backends' compact trajectory and its /trajectory views.
ddslam_add_library(ddslam_trajectory_record SOURCES src/trajectory_record.cpp
                   PUBLIC_DEPS ddslam_msg_conversions ddslam_checkpoint)

if(BUILD_TESTING)
  ddslam_add_gtest(runtime_transport_config_test SOURCES test/transport_config_test.cpp DEPS ddslam_runtime LABELS unit)
  ddslam_add_gtest(runtime_trajectory_record_test SOURCES test/trajectory_record_test.cpp
                   DEPS ddslam_trajectory_record LABELS unit)
  ddslam_add_gtest(runtime_imu_check_test SOURCES test/imu_check_test.cpp DEPS ddslam_msg_conversions LABELS unit)
endif()
