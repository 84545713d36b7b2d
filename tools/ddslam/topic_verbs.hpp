#pragma once
// `ddslam topic list|echo|hz`: look at any ddslam or ROS 2 topic through DDS discovery.
namespace ddslam::cli {
int TopicMain(int argc, char** argv);
}  // namespace ddslam::cli
