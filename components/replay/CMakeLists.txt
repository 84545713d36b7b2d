# replay: a dataset or bag to topics (pacing, lossless back-pressure, stamp order, mounts on
# /tf_static, waiting for subscribers), a library and the `replay` process.
ddslam_add_library(ddslam_replay
  SOURCES src/replay_config.cpp src/dataset_source.cpp src/record_messages.cpp src/replay_plan.cpp
          src/dataset_replay.cpp src/image_replay.cpp src/replay_process.cpp
  PUBLIC_DEPS ddslam_keys ddslam_runtime ddslam_datasets ddslam_rosbag ddslam_bag_dataset ddslam_msg_conversions ddslam_sim_camera
              ddslam_image_messages ddslam_camera_io)
ddslam_add_executable(replay SOURCES node/main.cpp DEPS ddslam_replay)

if(BUILD_TESTING)
  ddslam_add_gtest(replay_test SOURCES test/replay_plan_test.cpp test/replay_config_test.cpp test/replayer_test.cpp
                   DEPS ddslam_replay LABELS unit)
  target_compile_definitions(replay_test PRIVATE DDSLAM_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
endif()
