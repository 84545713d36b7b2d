#pragma once
// `ddslam eval ate|rpe|relations|landmarks`: accuracy of a trajectory or landmark map against a
// reference, printed for people or as JSON (--json).
namespace ddslam::cli {
int EvalMain(int argc, char** argv);
}  // namespace ddslam::cli
