# posegraph: the sparse 2D pose graph of the loop-closure back end (no DDS, no YAML).
find_package(Eigen3 REQUIRED NO_MODULE)
ddslam_add_library(ddslam_posegraph SOURCES src/pose_graph.cpp PUBLIC_DEPS ddslam_grid Eigen3::Eigen)

# Ceres (Debian libceres-dev, which tools/setup.sh installs): the reference solver of the agreement
# test and the comparison benchmark (reference/ceres_reference.hpp).
find_package(Ceres QUIET)
if(NOT Ceres_FOUND)
  message(STATUS "Ceres not found: the solver agreement test and comparison benchmark are not built (tools/setup.sh installs libceres-dev)")
endif()

if(BUILD_TESTING)
  ddslam_add_gtest(posegraph_test SOURCES test/pose_graph_test.cpp DEPS ddslam_posegraph LABELS unit)
  if(Ceres_FOUND)
    ddslam_add_gtest(posegraph_ceres_agreement_test SOURCES test/ceres_agreement_test.cpp DEPS ddslam_posegraph Ceres::ceres
                     LABELS unit)
    target_include_directories(posegraph_ceres_agreement_test PRIVATE reference)
  endif()
endif()

if(BUILD_BENCHMARKS)
  ddslam_add_executable(posegraph_bench SOURCES bench/pose_graph_bench.cpp DEPS ddslam_posegraph benchmark::benchmark)
  if(Ceres_FOUND)
    ddslam_add_executable(posegraph_solver_comparison_bench SOURCES bench/solver_comparison_bench.cpp
                          DEPS ddslam_posegraph Ceres::ceres benchmark::benchmark)
    target_include_directories(posegraph_solver_comparison_bench PRIVATE reference)
  endif()
endif()
