# replay: a dataset or bag to topics (pacing, lossless back-pressure, stamp order, mounts on
# /tf_static, waiting for subscribers), a library and the `replay` process.
# The camera parts (a simulated camera's frames rendered, image folders and videos) with OpenCV, or
# without it (DDSLAM_WITH_CAMERA=OFF) a refusal of such datasets by name.
if(DDSLAM_WITH_CAMERA)
  set(replay_camera_sources src/camera_frames.cpp src/image_replay.cpp)
  set(replay_camera_deps ddslam_sim_camera ddslam_image_messages ddslam_camera_io)
else()
  set(replay_camera_sources src/camera_absent.cpp)
  set(replay_camera_deps)
endif()
ddslam_add_library(ddslam_replay
  SOURCES src/replay_config.cpp src/dataset_source.cpp src/record_messages.cpp src/replay_plan.cpp
          src/dataset_replay.cpp src/replay_process.cpp ${replay_camera_sources}
  PUBLIC_DEPS ddslam_keys ddslam_runtime ddslam_datasets ddslam_rosbag ddslam_bag_dataset ddslam_msg_conversions
              ddslam_camera ddslam_camera_mounts
  PRIVATE_DEPS ${replay_camera_deps})
ddslam_add_executable(replay SOURCES node/main.cpp DEPS ddslam_replay)

if(BUILD_TESTING)
  ddslam_add_gtest(replay_test SOURCES test/replay_plan_test.cpp test/replay_config_test.cpp test/replayer_test.cpp
                   DEPS ddslam_replay LABELS unit)
  target_compile_definitions(replay_test PRIVATE DDSLAM_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
endif()
