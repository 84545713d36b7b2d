# datasets: readers of the bundled robotics logs into plain records (no DDS).
ddslam_add_library(ddslam_datasets SOURCES src/carmen.cpp src/coreslam.cpp src/dataset.cpp src/dead_reckoning.cpp src/mrclam.cpp src/simulator.cpp src/stamp_order.cpp src/synthetic_clock.cpp src/relations_file.cpp PUBLIC_DEPS ddslam_grid
                   PRIVATE_DEPS ZLIB::ZLIB ddslam_odometry ddslam_config)
# The simulated camera's renderer (OpenCV): a library of its own, so the readers stay free of it.
ddslam_add_library(ddslam_sim_camera SOURCES src/camera_renderer.cpp PUBLIC_DEPS ddslam_datasets ddslam_camera
                   opencv_core PRIVATE_DEPS opencv_imgproc ddslam_aruco)

if(BUILD_TESTING)
  ddslam_add_gtest(datasets_test SOURCES test/carmen_test.cpp test/coreslam_test.cpp test/mrclam_test.cpp
                   test/simulator_test.cpp test/stamp_order_test.cpp test/synthetic_clock_test.cpp test/relations_file_test.cpp DEPS ddslam_test_files ddslam_datasets ddslam_config LABELS unit)
endif()
if(BUILD_TESTING)
  ddslam_add_gtest(sim_camera_test SOURCES test/camera_renderer_test.cpp DEPS ddslam_sim_camera ddslam_config
                   opencv_imgproc LABELS unit)
endif()
