// A simulated world's camera frames, rendered with OpenCV (see camera_frames.hpp).
#include "camera_frames.hpp"

#include "camera/camera_renderer.hpp"
#include "image_messages.hpp"

namespace ddslam::replay {

struct RenderedCamera::Renderer {
  explicit Renderer(const datasets::SimulationConfig& world) : renderer(world), calibration(renderer.Calibration()) {}
  camera::CameraRenderer renderer;
  camera::CameraCalibration calibration;
};

RenderedCamera::RenderedCamera(const datasets::SimulationConfig& world)
    : renderer_(std::make_unique<Renderer>(world)) {}

RenderedCamera::~RenderedCamera() = default;

sensor_msgs::msg::dds_::Image_ RenderedCamera::Image(const datasets::CameraFrameRecord& frame,
                                                     const std::string& frame_id) const {
  return camera::ToImageMsg(renderer_->renderer.Render(frame), frame.stamp_s, frame_id);
}

sensor_msgs::msg::dds_::CameraInfo_ RenderedCamera::Info(double stamp_s, const std::string& frame_id) const {
  return camera::ToCameraInfoMsg(renderer_->calibration, stamp_s, frame_id);
}

}  // namespace ddslam::replay
