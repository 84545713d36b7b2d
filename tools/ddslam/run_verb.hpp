#pragma once
// `ddslam run DATASET --backend tinyslam|fastslam --out DIR`: the main job. Launches the replay
// graph over real DDS processes (lossless), waits until every scan is processed, has the map server
// save the map, and writes DIR/map.yaml, map.pgm, map.png, trajectory.tum, metrics.json, report.md
// and processes.log.
namespace ddslam::cli {
int RunMain(int argc, char** argv);
}  // namespace ddslam::cli
