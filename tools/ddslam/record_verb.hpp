#pragma once
// `ddslam record OUT.mcap [TOPIC...] [--all]`: records DDS topics into an MCAP file that Foxglove,
// the mcap CLI and `ros2 bag play` open (docs/ros2.md). Ctrl-C finishes the file.
namespace ddslam::cli {
int RecordMain(int argc, char** argv);
}
