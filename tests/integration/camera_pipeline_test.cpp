// The camera path through real processes over DDS, once per vendor pair: the camera process
// reading an image folder (the OpenCV tutorial photo) with a calibration file -> the aruco process
// -> /landmarks, raw and compressed; hostile frames a foreign peer sends; frames that arrive before
// any camera_info; an image folder replayed losslessly as a dataset.
#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <set>

#include "child_process.hpp"
#include "ddslam_msgs.h"
#include "image_messages.hpp"
#include "process_vendors.hpp"
#include "runtime/msg_conversions.hpp"
#include "transport/node.hpp"
#include "visualization_msgs.h"

namespace ddslam::testing {
namespace {

using namespace std::chrono;
using transport::QosProfile;
namespace dm = ddslam_msgs::msg::dds_;

const std::set<int> kPhotoIds = {23, 40, 62, 98, 124, 203};

std::string PhotoFolder() {
  std::string dir = ::testing::TempDir() + "camera_folder_XXXXXX";
  EXPECT_NE(mkdtemp(dir.data()), nullptr);
  const std::string photo = SourcePath("tests/data/aruco/singlemarkersoriginal.jpg");
  for (const char* name : {"frame_0.jpg", "frame_1.jpg", "frame_2.jpg"}) {
    std::system(("cp '" + photo + "' '" + dir + "/" + name + "'").c_str());
  }
  return dir;
}

std::vector<std::string> ArucoArgs(const Vendors& v, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {BinPath("aruco"),
                                   "--config",
                                   SourcePath("config/aruco.yaml"),
                                   "--set",
                                   "dds.vendor=" + v.slam,
                                   "--set",
                                   "dds.domain_id=" + std::to_string(v.domain),
                                   "--set",
                                   "aruco.marker_size_m=0.05"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

struct Case {
  Vendors vendors;
  bool compressed;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.vendors.slam << (c.compressed ? " compressed" : " raw"); }

class CameraToAruco : public ::testing::TestWithParam<Case> {};

TEST_P(CameraToAruco, TheTutorialPhotoGivesItsSixMarkersWithCovariancesInBaseLink) {
  const Case c = GetParam();
  const Vendors& v = c.vendors;
  const std::string folder = PhotoFolder();
  // The camera on the test's vendor, the detector on the other: the camera_info and the mount
  // (/tf_static) come from the camera process.
  ChildProcess camera({BinPath("camera"),
                       "--config",
                       SourcePath("config/camera.yaml"),
                       "--set",
                       "dds.vendor=" + v.test,
                       "--set",
                       "dds.domain_id=" + std::to_string(v.domain),
                       "--set",
                       "camera.source=folder:" + folder,
                       "--set",
                       "camera.fps=10",
                       "--set",
                       "camera.loop=true",
                       "--set",
                       "camera.calibration_file=" + SourcePath("tests/data/aruco/tutorial_camera_params.yml"),
                       "--set",
                       "camera.mount=[0.1, 0.0, 0.3, 0.0]",
                       "--set",
                       std::string("camera.publish_compressed=") + (c.compressed ? "true" : "false"),
                       "--set",
                       std::string("camera.publish_raw=") + (c.compressed ? "false" : "true")});
  // The compressed cases also turn the annotated debug image on.
  ChildProcess aruco(ArucoArgs(v, {"--set", std::string("aruco.input=") + (c.compressed ? "compressed" : "raw"),
                                   "--set", std::string("aruco.debug_image=") + (c.compressed ? "true" : "false")}));
  transport::Node node(TestTransport(v));
  std::optional<dm::LandmarkObservationArray_> six;
  size_t marker_arrays = 0;
  std::optional<dm::DetectorStatus_> status;
  std::optional<sensor_msgs::msg::dds_::Image_> debug;
  node.Subscribe<dm::LandmarkObservationArray_>("/landmarks", QosProfile::kSensor, [&](const auto& m, const auto&) {
    if (m.observations().size() == 6) six = m;
  });
  node.Subscribe<sensor_msgs::msg::dds_::Image_>("/aruco/debug_image", QosProfile::kSensor,
                                                 [&](const auto& m, const auto&) { debug = m; });
  node.Subscribe<visualization_msgs::msg::dds_::MarkerArray_>(
      "/aruco/markers", QosProfile::kSensor,
      [&](const auto& m, const auto&) { marker_arrays += m.markers().size() == 6; });
  node.Subscribe<dm::DetectorStatus_>("/aruco/status", QosProfile::kState,
                                      [&](const auto& m, const auto&) { status = m; });
  ASSERT_TRUE(
      node.SpinUntil([&] { return six && marker_arrays > 0 && status && (debug || !c.compressed); }, seconds(40)))
      << camera.output() << aruco.output();
  if (c.compressed) {
    EXPECT_EQ(debug->encoding(), "bgr8");
    EXPECT_EQ(debug->width(), 640u);
  } else {
    EXPECT_FALSE(debug);  // off by default
  }
  std::set<int> ids;
  for (const auto& o : six->observations()) {
    ids.insert(o.marker_id());
    // 5 cm markers photographed from 0.6-0.9 m, the camera 0.1 m ahead of base_link.
    EXPECT_GT(o.range_m(), 0.6);
    EXPECT_LT(o.range_m(), 1.1);
    EXPECT_LT(std::abs(o.bearing_rad()), 0.3);
    EXPECT_GT(o.covariance()[0], 0.0);
    EXPECT_GT(o.covariance()[3], 0.0);
    EXPECT_TRUE(o.has_marker_pose());
    EXPECT_NEAR(o.marker_pose().position().z(), 0.3, 0.2);  // about the camera's height
  }
  EXPECT_EQ(ids, kPhotoIds);
  EXPECT_EQ(six->header().frame_id(), "base_link");
  EXPECT_EQ(status->frames_dropped(), 0u) << status->last_drop_reason();
  EXPECT_GE(status->markers_detected(), 6u);
  camera.Signal(SIGINT);
  aruco.Signal(SIGINT);
  EXPECT_EQ(camera.WaitForExit(seconds(20)), 0) << camera.output();
  EXPECT_EQ(aruco.WaitForExit(seconds(20)), 0) << aruco.output();
  EXPECT_NE(aruco.output().find("camera mount from /tf_static"), std::string::npos) << aruco.output();
  std::system(("rm -rf '" + folder + "'").c_str());
}

INSTANTIATE_TEST_SUITE_P(Vendors, CameraToAruco,
                         ::testing::Values(Case{{"cyclonedds", "fastdds", 107}, false},
                                           Case{{"fastdds", "cyclonedds", 108}, false},
                                           Case{{"cyclonedds", "cyclonedds", 109}, true},
                                           Case{{"fastdds", "fastdds", 110}, true}),
                         [](const auto& param_info) {
                           const Case& c = param_info.param;
                           return c.vendors.slam + "_" + c.vendors.test + (c.compressed ? "_compressed" : "_raw");
                         });

class ArucoInput : public ::testing::TestWithParam<Vendors> {};

TEST_P(ArucoInput, MalformedFramesAreDroppedAndCountedAndTheFramesAroundThemAreProcessed) {
  // A foreign camera peer: frames before its camera_info (held, then processed), then a good frame,
  // a frame whose data is short, an unknown encoding, a 100000-px-wide claim, a NaN stamp... and a
  // good frame. Lossless so that every sample's fate is known.
  const Vendors v = GetParam();
  ChildProcess aruco(ArucoArgs(
      v, {"--set", "dds.topic_qos./camera/image_raw=lossless", "--set", "dds.topic_qos./camera/camera_info=lossless",
          "--set", "dds.topic_qos./landmarks=lossless", "--set", "aruco.calibration_wait_s=60"}));
  transport::TransportConfig tc = TestTransport(v);
  tc.topic_qos = {{"/camera/image_raw", QosProfile::kLossless},
                  {"/camera/camera_info", QosProfile::kLossless},
                  {"/landmarks", QosProfile::kLossless}};
  transport::Node node(tc);
  auto images = node.CreatePublisher<sensor_msgs::msg::dds_::Image_>("/camera/image_raw", QosProfile::kSensor);
  auto info = node.CreatePublisher<sensor_msgs::msg::dds_::CameraInfo_>("/camera/camera_info", QosProfile::kSensor);
  std::vector<dm::LandmarkObservationArray_> landmarks;
  std::optional<dm::DetectorStatus_> status;
  std::string reasons;  // every drop reason the status messages gave
  node.Subscribe<dm::LandmarkObservationArray_>("/landmarks", QosProfile::kLossless,
                                                [&](const auto& m, const auto&) { landmarks.push_back(m); });
  node.Subscribe<dm::DetectorStatus_>("/aruco/status", QosProfile::kState, [&](const auto& m, const auto&) {
    status = m;
    if (reasons.find(m.last_drop_reason()) == std::string::npos) reasons += m.last_drop_reason() + "\n";
  });
  ASSERT_TRUE(node.SpinUntil([&] { return images->MatchedCount() > 0 && info->MatchedCount() > 0; }, seconds(20)))
      << aruco.output();
  const cv::Mat photo = cv::imread(SourcePath("tests/data/aruco/singlemarkersoriginal.jpg"), cv::IMREAD_COLOR);
  const auto good = [&](double stamp_s) { return camera::ToImageMsg(photo, stamp_s, "camera_optical_frame"); };
  ASSERT_TRUE(images->Publish(good(1.0)));  // before any camera_info: held
  ASSERT_TRUE(images->Publish(good(1.1)));
  camera::CameraCalibration calibration = camera::IdealCalibration(640, 480, 628.158, 628.156, 324.099, 260.908);
  auto bad_info = camera::ToCameraInfoMsg(calibration, 1.1, "camera_optical_frame");
  bad_info.k()[0] = std::nan("");  // ignored with a warning
  ASSERT_TRUE(info->Publish(bad_info));
  ASSERT_TRUE(info->Publish(camera::ToCameraInfoMsg(calibration, 1.2, "camera_optical_frame")));
  ASSERT_TRUE(images->Publish(good(1.3)));
  auto short_data = good(1.4);
  short_data.data().resize(1000);
  ASSERT_TRUE(images->Publish(short_data));
  auto encoding = good(1.5);
  encoding.encoding("yuv422_yuy2");
  ASSERT_TRUE(images->Publish(encoding));
  auto huge = good(1.6);
  huge.width(100000);
  huge.step(300000);
  ASSERT_TRUE(images->Publish(huge));
  auto stamp = good(1.7);
  stamp.header().stamp().sec(-5);
  ASSERT_TRUE(images->Publish(stamp));
  ASSERT_TRUE(images->Publish(good(1.8)));
  ASSERT_TRUE(
      node.SpinUntil([&] { return landmarks.size() >= 4 && status && status->frames_received() >= 8; }, seconds(30)))
      << landmarks.size() << " landmark messages\n"
      << aruco.output();
  aruco.Signal(SIGINT);
  EXPECT_EQ(aruco.WaitForExit(seconds(20)), 0) << aruco.output();
  node.SpinUntil([&] { return status && status->frames_processed() >= 4; }, seconds(5));
  ASSERT_EQ(landmarks.size(), 4u);  // 1.0 and 1.1 (held), 1.3, 1.8
  const double expected_stamps[4] = {1.0, 1.1, 1.3, 1.8};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(msgs::ToSeconds(landmarks[i].header().stamp()), expected_stamps[i], 1e-6);
    EXPECT_EQ(landmarks[i].observations().size(), 6u);
  }
  EXPECT_EQ(status->frames_received(), 8u);
  EXPECT_EQ(status->frames_dropped(), 4u);
  EXPECT_EQ(status->frames_processed(), 4u);
  // Each drop is named in the status (the log is rate-limited: its first warning is there).
  EXPECT_NE(reasons.find("/camera/image_raw: data holds 1000 bytes"), std::string::npos) << reasons;
  EXPECT_NE(reasons.find("encoding 'yuv422_yuy2'"), std::string::npos) << reasons;
  EXPECT_NE(reasons.find("larger than 8192"), std::string::npos) << reasons;
  EXPECT_NE(reasons.find("stamp is not a valid time"), std::string::npos) << reasons;
  const std::string& log = aruco.output();
  EXPECT_NE(log.find("holds 1000 bytes"), std::string::npos) << log;
  EXPECT_NE(log.find("ignored a camera_info"), std::string::npos) << log;
}

TEST_P(ArucoInput, AnImageFolderReplaysLosslesslyThroughTheDetector) {
  Vendors v = GetParam();
  v.domain += 2;  // a domain of its own (ctest runs cases in parallel)
  const std::string folder = PhotoFolder();
  ChildProcess aruco(
      ArucoArgs(v, {"--set", "dds.topic_qos./camera/image_raw=lossless", "--set",
                    "dds.topic_qos./camera/camera_info=lossless", "--set", "dds.topic_qos./landmarks=lossless"}));
  transport::TransportConfig tc = TestTransport(v);
  tc.topic_qos = {{"/landmarks", QosProfile::kLossless}};
  transport::Node node(tc);
  std::vector<double> stamps;
  node.Subscribe<dm::LandmarkObservationArray_>("/landmarks", QosProfile::kLossless, [&](const auto& m, const auto&) {
    if (m.observations().size() == 6) stamps.push_back(msgs::ToSeconds(m.header().stamp()));
  });
  ChildProcess replay({BinPath("ddslam"), "replay", folder, "--lossless", "--fps", "4", "--calibration",
                       SourcePath("tests/data/aruco/tutorial_camera_params.yml"), "--quiet", "--set",
                       "dds.vendor=" + v.test, "--set", "dds.domain_id=" + std::to_string(v.domain)});
  EXPECT_EQ(replay.WaitForExit(seconds(60)), 0) << replay.output();
  EXPECT_NE(replay.output().find("sent /camera/image_raw 3"), std::string::npos) << replay.output();
  ASSERT_TRUE(node.SpinUntil([&] { return stamps.size() >= 3; }, seconds(20))) << aruco.output();
  EXPECT_EQ(stamps, (std::vector<double>{0.0, 0.25, 0.5}));
  aruco.Signal(SIGINT);
  EXPECT_EQ(aruco.WaitForExit(seconds(20)), 0) << aruco.output();
  std::system(("rm -rf '" + folder + "'").c_str());
}

INSTANTIATE_TEST_SUITE_P(Vendors, ArucoInput,
                         ::testing::Values(Vendors{"cyclonedds", "fastdds", 111},
                                           Vendors{"fastdds", "cyclonedds", 112}),
                         [](const auto& param_info) { return param_info.param.slam + "_" + param_info.param.test; });

}  // namespace
}  // namespace ddslam::testing
