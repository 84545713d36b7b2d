# posegraph: the sparse 2D pose graph of the loop-closure back end (no DDS, no YAML).
find_package(Eigen3 REQUIRED NO_MODULE)
ddslam_add_library(ddslam_posegraph SOURCES src/pose_graph.cpp PUBLIC_DEPS ddslam_grid Eigen3::Eigen)

if(BUILD_TESTING)
  ddslam_add_gtest(posegraph_test SOURCES test/pose_graph_test.cpp DEPS ddslam_posegraph LABELS unit)
endif()

if(BUILD_BENCHMARKS)
  ddslam_add_executable(posegraph_bench SOURCES bench/pose_graph_bench.cpp DEPS ddslam_posegraph benchmark::benchmark)
endif()
