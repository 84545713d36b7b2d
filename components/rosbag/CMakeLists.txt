# rosbag: rosbag2 recordings in (MCAP and sqlite3), ROS 1 bags in (their messages converted to CDR)
# and MCAP out; no DDS (the bytes are CDR as recorded or converted).
ddslam_add_library(ddslam_rosbag SOURCES src/chunk_codec.cpp src/mcap_records.cpp src/mcap_reader.cpp
                   src/mcap_writer.cpp src/bag_reader.cpp src/offered_qos.cpp src/md5.cpp src/ros1_definition.cpp
                   src/ros1_to_cdr.cpp src/cdr_to_ros1.cpp src/ros1_records.cpp src/ros1_bag.cpp src/ros1_bag_writer.cpp src/ros1_definitions.cpp
                   PRIVATE_DEPS ZLIB::ZLIB BZip2::BZip2 PkgConfig::ZSTD PkgConfig::LZ4 SQLite::SQLite3 yaml-cpp)

if(BUILD_TESTING)
  ddslam_add_gtest(rosbag_test SOURCES test/mcap_test.cpp test/bag_reader_test.cpp test/ros1_message_test.cpp
                   test/ros1_bag_test.cpp DEPS ddslam_rosbag SQLite::SQLite3 LABELS unit)
endif()

# A bag as a dataset (decodes scans, odometry and /tf_static with the generated types).
ddslam_add_library(ddslam_bag_dataset SOURCES dataset/bag_dataset.cpp INCLUDE_DIR dataset
                   PUBLIC_DEPS ddslam_datasets PRIVATE_DEPS ddslam_rosbag ddslam_msg_conversions ddslam_msgs)
# The MCAP recorder over the transport's raw readers (ddslam record, ddslam run --record).
ddslam_add_library(ddslam_recorder SOURCES node/recorder.cpp INCLUDE_DIR node
                   PUBLIC_DEPS ddslam_rosbag ddslam_transport PRIVATE_DEPS ddslam_log)
