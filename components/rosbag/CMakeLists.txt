# rosbag: rosbag2 recordings in (MCAP and sqlite3) and MCAP out; no DDS (the bytes are CDR as recorded).
ddslam_add_library(ddslam_rosbag SOURCES src/chunk_codec.cpp src/mcap_records.cpp src/mcap_reader.cpp
                   src/mcap_writer.cpp src/bag_reader.cpp src/offered_qos.cpp
                   PRIVATE_DEPS ZLIB::ZLIB PkgConfig::ZSTD PkgConfig::LZ4 SQLite::SQLite3 yaml-cpp)

if(BUILD_TESTING)
  ddslam_add_gtest(rosbag_test SOURCES test/mcap_test.cpp test/bag_reader_test.cpp
                   DEPS ddslam_rosbag SQLite::SQLite3 LABELS unit)
endif()
