# aruco: the marker detector and range/bearing measurement (OpenCV aruco + calib3d, no DDS) and the
# aruco process.
find_package(Eigen3 REQUIRED NO_MODULE)
ddslam_add_library(ddslam_aruco SOURCES src/dictionary.cpp src/marker_detector.cpp src/marker_measurement.cpp
                   PUBLIC_DEPS ddslam_camera opencv_core opencv_aruco Eigen3::Eigen
                   PRIVATE_DEPS opencv_imgproc opencv_calib3d)

# The range/bearing accuracy curve on rendered markers (docs/aruco.md).
ddslam_add_executable(aruco_accuracy SOURCES bench/aruco_accuracy.cpp DEPS ddslam_aruco ddslam_sim_camera)
ddslam_add_library(ddslam_aruco_node_config SOURCES node/node_config.cpp INCLUDE_DIR node
                   PUBLIC_DEPS ddslam_aruco ddslam_config PRIVATE_DEPS ddslam_runtime)
ddslam_add_executable(aruco SOURCES node/main.cpp node/aruco_node.cpp node/optical_mounts.cpp
                      DEPS ddslam_runtime ddslam_msg_conversions ddslam_aruco_node_config ddslam_image_messages
                           ddslam_camera_io opencv_imgproc)

if(BUILD_TESTING)
  ddslam_add_gtest(aruco_test SOURCES test/aruco_test.cpp DEPS ddslam_aruco ddslam_sim_camera opencv_imgcodecs
                   opencv_imgproc LABELS unit)
  ddslam_add_gtest(aruco_node_config_test SOURCES test/node_config_test.cpp DEPS ddslam_aruco_node_config LABELS unit)
endif()

if(BUILD_BENCHMARKS)
  ddslam_add_executable(aruco_detect_bench SOURCES bench/aruco_detect_bench.cpp
                        DEPS ddslam_aruco ddslam_sim_camera opencv_imgcodecs benchmark::benchmark)
endif()
