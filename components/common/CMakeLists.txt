# common: logging, configuration loading and validation, the process skeleton.
ddslam_add_library(ddslam_log SOURCES src/log.cpp PUBLIC_DEPS Threads::Threads)
ddslam_add_library(ddslam_config SOURCES src/config.cpp src/key_loader.cpp PUBLIC_DEPS yaml-cpp ddslam_keys)
# Fixed-memory quantiles of update times.
ddslam_add_library(ddslam_duration_summary SOURCES src/duration_summary.cpp)
# Checkpoint files of the SLAM backends (atomic, checksummed, zlib-compressed).
ddslam_add_library(ddslam_checkpoint SOURCES src/checkpoint_file.cpp PUBLIC_DEPS ddslam_config ddslam_keys ddslam_log ddslam_grid Threads::Threads
                   PRIVATE_DEPS ZLIB::ZLIB)
# The skeleton reads the transport section, so it sits above the transport library.
ddslam_add_library(ddslam_runtime SOURCES src/component.cpp PUBLIC_DEPS ddslam_config ddslam_log ddslam_transport ddslam_grid)

if(BUILD_TESTING)
  ddslam_add_gtest(common_config_test SOURCES test/config_test.cpp test/key_loader_test.cpp DEPS ddslam_config ddslam_test_files LABELS unit)
  ddslam_add_gtest(common_checkpoint_test SOURCES test/checkpoint_file_test.cpp DEPS ddslam_checkpoint LABELS unit)
  ddslam_add_gtest(common_duration_summary_test SOURCES test/duration_summary_test.cpp DEPS ddslam_duration_summary
                   LABELS unit)
  ddslam_add_gtest(common_transport_config_test SOURCES test/transport_config_test.cpp DEPS ddslam_runtime LABELS unit)
endif()

# Message <-> core conversions shared by the nodes.
ddslam_add_library(ddslam_msg_conversions SOURCES src/msg_conversions.cpp src/static_mounts.cpp
                   PUBLIC_DEPS ddslam_msgs ddslam_grid ddslam_map_io ddslam_log ddslam_transport)
# The backends' compact trajectory and its /trajectory views.
ddslam_add_library(ddslam_trajectory_record SOURCES src/trajectory_record.cpp
                   PUBLIC_DEPS ddslam_msg_conversions ddslam_checkpoint)
if(BUILD_TESTING)
  ddslam_add_gtest(common_trajectory_record_test SOURCES test/trajectory_record_test.cpp
                   DEPS ddslam_trajectory_record LABELS unit)
endif()
