#pragma once
// What the replay needs of the camera parts (OpenCV) for a simulated world's camera: its frames
// rendered as they are sent. Builds without the camera parts (DDSLAM_WITH_CAMERA=OFF) link
// camera_absent.cpp instead, which refuses such worlds (and image folders and videos, ReplayImages)
// with a clear error.
#include <memory>
#include <string>

#include "datasets/dataset.hpp"
#include "sensor_msgs.h"

namespace ddslam::replay {

// A simulated world's camera: each frame rendered, and the camera_info it is sent with.
class RenderedCamera {
 public:
  // Throws datasets::DatasetError for a world whose camera cannot be rendered, or in a build
  // without the camera parts.
  explicit RenderedCamera(const datasets::SimulationConfig& world);
  ~RenderedCamera();
  sensor_msgs::msg::dds_::Image_ Image(const datasets::CameraFrameRecord& frame, const std::string& frame_id) const;
  sensor_msgs::msg::dds_::CameraInfo_ Info(double stamp_s, const std::string& frame_id) const;

 private:
  struct Renderer;
  std::unique_ptr<Renderer> renderer_;
};

}  // namespace ddslam::replay
