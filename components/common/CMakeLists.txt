# common: the layer under transport (no DDS): logging, layered configuration and key loading,
# checkpoint files, duration quantiles, the monotonic clock, the progress bar, the topic names.
# The process skeleton and the message conversions above transport are components/runtime.
ddslam_add_library(ddslam_log SOURCES src/log.cpp PUBLIC_DEPS Threads::Threads)
ddslam_add_library(ddslam_config SOURCES src/config.cpp src/key_loader.cpp PUBLIC_DEPS yaml-cpp ddslam_keys)
# Fixed-memory quantiles of update times.
ddslam_add_library(ddslam_duration_summary SOURCES src/duration_summary.cpp)
# Checkpoint files of the SLAM backends (atomic, checksummed, zlib-compressed).
ddslam_add_library(ddslam_checkpoint SOURCES src/checkpoint_file.cpp PUBLIC_DEPS ddslam_config ddslam_keys ddslam_log ddslam_grid Threads::Threads
                   PRIVATE_DEPS ZLIB::ZLIB)

if(BUILD_TESTING)
  ddslam_add_gtest(common_config_test SOURCES test/config_test.cpp test/key_loader_test.cpp DEPS ddslam_config ddslam_test_files LABELS unit)
  ddslam_add_gtest(common_checkpoint_test SOURCES test/checkpoint_file_test.cpp DEPS ddslam_checkpoint LABELS unit)
  ddslam_add_gtest(common_duration_summary_test SOURCES test/duration_summary_test.cpp DEPS ddslam_duration_summary
                   LABELS unit)
endif()
