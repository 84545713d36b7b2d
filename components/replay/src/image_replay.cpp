// Image folders and videos to /camera/image_raw (or /compressed) and /camera/camera_info (see replay.hpp).
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "camera/calibration_file.hpp"
#include "camera/image_source.hpp"
#include "common/topics.hpp"
#include "image_messages.hpp"
#include "replay/replay.hpp"
#include "replay/replay_plan.hpp"
#include "runtime/component.hpp"

namespace ddslam::replay {
namespace {

using namespace std::chrono;

// The image topic's publisher (raw or jpeg) and the camera_info's.
struct ImagePublishers {
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::Image_>> raw;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::CompressedImage_>> jpeg;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::CameraInfo_>> info;
  std::string optical_frame;  // the images' frame_id, under the replay's namespace

  size_t Matched() const { return raw ? raw->MatchedCount() : jpeg->MatchedCount(); }
  bool Acknowledged() const {
    constexpr seconds kWithin{60};
    return (raw ? raw->WaitForAcknowledgments(kWithin) : jpeg->WaitForAcknowledgments(kWithin)) &&
           info->WaitForAcknowledgments(kWithin);
  }
};

// One frame with its camera_info (the calibration's, or an uncalibrated one of the frame's size).
bool PublishFrame(const camera::CameraCalibration* calibration, const camera::Frame& frame, ImagePublishers& out) {
  const std::string& optical = out.optical_frame;
  const camera::CameraCalibration info = camera::CalibrationForFrame(calibration, frame.image.cols, frame.image.rows);
  bool ok = out.info->Publish(camera::ToCameraInfoMsg(info, frame.stamp_s, optical));
  ok = ok && (out.raw ? out.raw->Publish(camera::ToImageMsg(frame.image, frame.stamp_s, optical))
                      : out.jpeg->Publish(camera::ToCompressedMsg(frame.image, frame.stamp_s, optical, 90)));
  return ok;
}

}  // namespace

int ReplayImages(const ReplayConfig& o, transport::Node& node, const std::string& log_name) {
  camera::SourceSettings settings;
  settings.fps = o.image_rate_hz;
  settings.stamps_file = o.stamps_file;
  std::unique_ptr<camera::ImageSource> source;
  camera::CameraCalibration calibration;
  try {
    source = camera::OpenImageSource(o.dataset, settings);
    if (!o.calibration.empty()) calibration = camera::LoadCalibrationFile(o.calibration);
  } catch (const std::runtime_error& e) {
    std::cerr << log_name << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  const auto profile = o.lossless ? transport::QosProfile::kLossless : transport::QosProfile::kSensor;
  const std::string image_topic = node.Resolve(o.compressed ? topics::kCameraImageCompressed : topics::kCameraImage);
  ImagePublishers out;
  out.optical_frame = node.Frame(datasets::DatasetFrames{}.optical);
  if (o.compressed) {
    out.jpeg = node.CreatePublisher<sensor_msgs::msg::dds_::CompressedImage_>(image_topic, profile);
  } else {
    out.raw = node.CreatePublisher<sensor_msgs::msg::dds_::Image_>(image_topic, profile);
  }
  out.info = node.CreatePublisher<sensor_msgs::msg::dds_::CameraInfo_>(topics::kCameraInfo, profile);
  const size_t wanted = o.SubscribersWanted();
  if (wanted > 0 && !node.SpinUntil([&] { return out.Matched() >= wanted; },
                                    duration_cast<nanoseconds>(duration<double>(o.wait_s)))) {
    std::cerr << log_name << ": no subscriber for " << image_topic << " within " << o.wait_s << " s\n";
    return kExitFailure;
  }
  std::cerr << log_name << ": " << source->Describe() << (o.calibration.empty() ? ", uncalibrated" : "") << "\n";
  const auto wall_start = steady_clock::now();
  double first_s = -1;
  size_t sent = 0, failed = 0;
  bool size_checked = o.calibration.empty();
  while (!node.stopped()) {
    std::optional<camera::Frame> frame = source->Next();
    if (!frame) break;
    if (first_s < 0) first_s = frame->stamp_s;
    if (frame->stamp_s - first_s < o.start_s) continue;
    if (o.duration_s > 0 && frame->stamp_s - first_s > o.start_s + o.duration_s) break;
    if (!o.lossless) {
      std::this_thread::sleep_until(wall_start + duration_cast<steady_clock::duration>(duration<double>(
                                                     (frame->stamp_s - first_s - o.start_s) / o.rate)));
    }
    if (!size_checked) {
      const std::string warning = camera::CheckFrameSize(calibration, frame->image.cols, frame->image.rows);
      if (!warning.empty()) std::cerr << log_name << ": " << o.calibration << ": " << warning << "\n";
      size_checked = true;
    }
    const bool ok = PublishFrame(o.calibration.empty() ? nullptr : &calibration, *frame, out);
    sent += ok;
    failed += !ok;
  }
  if (o.lossless && !out.Acknowledged()) {
    std::cerr << log_name << ": subscribers did not acknowledge every frame within 60 s\n";
    ++failed;
  }
  std::cout << "sent " << image_topic << " " << sent << ", " << node.Resolve(topics::kCameraInfo) << " " << sent
            << "; failed " << failed << std::endl;
  return failed == 0 ? kExitOk : kExitFailure;
}

}  // namespace ddslam::replay
