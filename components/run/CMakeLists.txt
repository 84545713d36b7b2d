# run: `ddslam run`'s orchestration as a library: the dataset summarised, the replay graph launched
# and drained, the results collected, scored and written.
ddslam_add_library(ddslam_run
  SOURCES src/dataset_summary.cpp src/graph_overrides.cpp src/graph_context.cpp src/run_collector.cpp
          src/run_graph.cpp src/run_report.cpp src/scan_placement.cpp src/map_save_client.cpp src/robots_run.cpp
  PUBLIC_DEPS ddslam_runtime ddslam_datasets ddslam_eval ddslam_launcher ddslam_replay ddslam_map_io
              ddslam_msg_conversions ddslam_recorder)
target_compile_definitions(ddslam_run PRIVATE DDSLAM_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")

if(BUILD_TESTING)
  ddslam_add_gtest(run_test SOURCES test/graph_overrides_test.cpp test/dataset_summary_test.cpp
                   test/run_report_test.cpp test/robots_run_test.cpp DEPS ddslam_run ddslam_test_files LABELS unit)
  target_compile_definitions(run_test PRIVATE DDSLAM_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
endif()
