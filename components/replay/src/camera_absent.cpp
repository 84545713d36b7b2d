// The replay in a build without the camera parts (DDSLAM_WITH_CAMERA=OFF, as the README's first
// command configures it): simulated cameras, image folders and videos are refused by name.
#include <iostream>

#include "camera_frames.hpp"
#include "replay/replay.hpp"
#include "runtime/component.hpp"

namespace ddslam::replay {
namespace {

constexpr const char* kNoCameraParts =
    "this build has no camera parts (configured with -DDDSLAM_WITH_CAMERA=OFF, as the README's first "
    "command builds); tools/setup.sh --processes builds them";

}  // namespace

struct RenderedCamera::Renderer {};

RenderedCamera::RenderedCamera(const datasets::SimulationConfig& /*world*/) {
  throw datasets::DatasetError(std::string("the world has a camera, but ") + kNoCameraParts);
}

RenderedCamera::~RenderedCamera() = default;

sensor_msgs::msg::dds_::Image_ RenderedCamera::Image(const datasets::CameraFrameRecord& /*frame*/,
                                                     const std::string& /*frame_id*/) const {
  return {};  // never reached: no RenderedCamera is made in this build
}

sensor_msgs::msg::dds_::CameraInfo_ RenderedCamera::Info(double /*stamp_s*/, const std::string& /*frame_id*/) const {
  return {};
}

int ReplayImages(const ReplayConfig& config, transport::Node& /*node*/, const std::string& log_name) {
  std::cerr << log_name << ": " << config.dataset << ": an image folder or video, but " << kNoCameraParts << "\n";
  return kExitBadInput;
}

}  // namespace ddslam::replay
