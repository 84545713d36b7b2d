# camera: calibration, frame sources (OpenCV videoio/imgcodecs, no DDS) and the camera driver process.
# The calibration, image files told apart by name and the camera's mount need no OpenCV: the replay
# uses them in builds without the camera parts (DDSLAM_WITH_CAMERA=OFF) too.
ddslam_add_library(ddslam_camera SOURCES src/calibration.cpp src/image_files.cpp)
ddslam_add_library(ddslam_camera_mounts SOURCES node/camera_mounts.cpp INCLUDE_DIR node PUBLIC_DEPS ddslam_msgs
                   PRIVATE_DEPS ddslam_msg_conversions)
if(NOT DDSLAM_WITH_CAMERA)
  return()
endif()
ddslam_add_library(ddslam_camera_io SOURCES src/calibration_file.cpp src/image_source.cpp
                   PUBLIC_DEPS ddslam_camera opencv_core
                   PRIVATE_DEPS yaml-cpp opencv_imgcodecs opencv_imgproc opencv_videoio ddslam_config)
# The simulated camera (OpenCV): a world's markers rendered as the camera would see them, for the
# replay of a world with a camera (the simulator decides where the robot was, this what it saw).
ddslam_add_library(ddslam_sim_camera SOURCES src/camera_renderer.cpp PUBLIC_DEPS ddslam_datasets ddslam_camera
                   opencv_core PRIVATE_DEPS opencv_imgproc ddslam_aruco)
# Image / CameraInfo messages <-> OpenCV, shared by the camera and aruco processes and the replay.
ddslam_add_library(ddslam_image_messages SOURCES node/image_messages.cpp INCLUDE_DIR node
                   PUBLIC_DEPS ddslam_camera ddslam_msgs opencv_core PRIVATE_DEPS ddslam_msg_conversions
                   opencv_imgcodecs opencv_imgproc)
# The process's declared keys (also listed by `ddslam config`).
ddslam_add_library(ddslam_camera_node_config SOURCES node/node_config.cpp INCLUDE_DIR node PUBLIC_DEPS ddslam_runtime ddslam_camera_io)
ddslam_add_executable(camera SOURCES node/main.cpp node/camera_node.cpp
                      DEPS ddslam_camera_node_config ddslam_runtime ddslam_msg_conversions ddslam_image_messages ddslam_camera_mounts
                           ddslam_camera_io opencv_imgproc)

if(BUILD_TESTING)
  ddslam_add_gtest(camera_test SOURCES test/calibration_test.cpp test/image_source_test.cpp
                   test/image_messages_test.cpp
                   DEPS ddslam_camera_io ddslam_image_messages ddslam_msg_conversions opencv_imgcodecs opencv_videoio
                        opencv_imgproc LABELS unit)
  ddslam_add_gtest(sim_camera_test SOURCES test/camera_renderer_test.cpp DEPS ddslam_sim_camera ddslam_config
                   opencv_imgproc LABELS unit)
endif()
