// ddslam_bench_aruco_latency: image stamp -> /landmarks latency through DDS. Publishes the
// tutorial photo (640x480 bgr8, six markers) with its camera_info at --rate-hz for --duration-s to
// a running aruco process (the camera mount latched on /tf_static first), receives /landmarks, and prints the latency
// percentiles from publishing a frame to receiving its observations (one clock: both ends are in this process).
//   ddslam_bench_aruco_latency [--rate-hz 30] [--duration-s 20] [--set dds.domain_id=N] ...
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <thread>
#include <vector>

#include "camera_mounts.hpp"
#include "common/topics.hpp"
#include "ddslam_msgs.h"
#include "image_messages.hpp"
#include "runtime/component.hpp"
#include "runtime/msg_conversions.hpp"
#include "transport/node.hpp"

namespace {

using namespace ddslam;
using Clock = std::chrono::steady_clock;

// What the tool is asked to do.
struct LatencyOptions {
  double rate_hz = 30;
  double duration_s = 20;
  std::string photo;
};

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

int Measure(const LatencyOptions& o, ComponentContext& context) {
  transport::Node node(context.transport());
  context.OnStop([&node] { node.Stop(); });
  const cv::Mat photo = cv::imread(o.photo, cv::IMREAD_COLOR);
  if (photo.empty()) {
    std::fprintf(stderr, "%s: cannot read the photo\n", o.photo.c_str());
    return kExitBadInput;
  }
  auto images =
      node.CreatePublisher<sensor_msgs::msg::dds_::Image_>(topics::kCameraImage, transport::QosProfile::kSensor);
  auto info =
      node.CreatePublisher<sensor_msgs::msg::dds_::CameraInfo_>(topics::kCameraInfo, transport::QosProfile::kSensor);
  // The mount, latched, as the camera process sends it.
  auto mount =
      node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>(topics::kTfStatic, transport::QosProfile::kLatched);
  mount->Publish(camera::CameraMountTransforms(0, "base_link", "camera_link", "camera_optical_frame", 0, 0, 0.2, 0));
  std::map<int64_t, Clock::time_point> sent;
  std::vector<double> latencies_ms;
  size_t markers = 0;
  node.Subscribe<ddslam_msgs::msg::dds_::LandmarkObservationArray_>(
      topics::kLandmarks, transport::QosProfile::kSensor, [&](const auto& m, const auto&) {
        const int64_t key = static_cast<int64_t>(m.header().stamp().sec()) * 1000000000 + m.header().stamp().nanosec();
        const auto it = sent.find(key);
        if (it == sent.end()) return;
        latencies_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - it->second).count());
        markers += m.observations().size();
        sent.erase(it);
      });
  if (!node.SpinUntil([&] { return images->MatchedCount() > 0 && info->MatchedCount() > 0; },
                      std::chrono::seconds(20))) {
    std::fprintf(stderr, "no aruco process subscribed within 20 s\n");
    return kExitFailure;
  }
  const camera::CameraCalibration calibration = camera::IdealCalibration(640, 480, 628.158, 628.156, 324.099, 260.908);
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate_hz));
  const auto start = Clock::now();
  size_t frames = 0;
  for (auto next = start; !node.stopped() && Clock::now() - start < std::chrono::duration<double>(o.duration_s);
       next += period) {
    node.SpinUntil([&] { return Clock::now() >= next; }, next - Clock::now());
    const double stamp_s = 1000.0 + static_cast<double>(frames) / o.rate_hz;
    const auto message = camera::ToImageMsg(photo, stamp_s, "camera_optical_frame");
    info->Publish(camera::ToCameraInfoMsg(calibration, stamp_s, "camera_optical_frame"));
    sent[static_cast<int64_t>(message.header().stamp().sec()) * 1000000000 + message.header().stamp().nanosec()] =
        Clock::now();
    images->Publish(message);
    ++frames;
  }
  node.SpinUntil([&] { return sent.empty(); }, std::chrono::seconds(2));
  std::printf("frames sent %zu, answered %zu (%.2f markers each); latency ms: p50 %.2f  p90 %.2f  p99 %.2f  max %.2f\n",
              frames, latencies_ms.size(),
              latencies_ms.empty() ? 0.0 : static_cast<double>(markers) / static_cast<double>(latencies_ms.size()),
              Percentile(latencies_ms, 0.5), Percentile(latencies_ms, 0.9), Percentile(latencies_ms, 0.99),
              Percentile(latencies_ms, 1.0));
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  LatencyOptions options;
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--rate-hz" && i + 1 < argc) {
      options.rate_hz = std::atof(argv[++i]);
    } else if (a == "--duration-s" && i + 1 < argc) {
      options.duration_s = std::atof(argv[++i]);
    } else if (a == "--photo" && i + 1 < argc) {
      options.photo = argv[++i];
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (!(options.rate_hz > 0) || !(options.duration_s > 0) || options.photo.empty()) {
    std::fprintf(stderr, "usage: ddslam_bench_aruco_latency --photo JPG [--rate-hz R > 0] [--duration-s S > 0]\n");
    return kExitConfig;
  }
  return RunComponent<LatencyOptions>(static_cast<int>(rest.size()), rest.data(),
                                      {"ddslam_bench_aruco_latency", "image stamp -> /landmarks latency", "",
                                       [&](const ConfigTree&) { return options; }, Measure});
}
