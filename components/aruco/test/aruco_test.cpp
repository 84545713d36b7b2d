// The aruco core on rendered markers (the simulated camera, whose ground truth is exact) and on
// the OpenCV tutorial photo: range/bearing accuracy, small markers, degraded photos, the noise
// model, the mount, and frames that hold nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "aruco/dictionary.hpp"
#include "aruco/marker_detector.hpp"
#include "aruco/marker_measurement.hpp"
#include "camera/camera_renderer.hpp"

namespace ddslam::aruco {
namespace {

std::string SourcePath(const std::string& relative) {
  const char* root = std::getenv("DDSLAM_SOURCE_DIR");
  return std::string(root != nullptr ? root : ".") + "/" + relative;
}

// One marker (id 7, a post facing the camera) at `range_m` and `bearing_rad` from a 640x480
// camera with focal length `focal_px` at the robot's origin, 0.25 m above the floor.
datasets::SimulationConfig OneMarker(double range_m, double bearing_rad, double size_m, double focal_px) {
  datasets::SimulationConfig world;
  world.camera.enabled = true;
  world.camera.fx_px = world.camera.fy_px = focal_px;
  world.markers.size_m = size_m;
  world.landmarks[7] = {range_m * std::cos(bearing_rad), range_m * std::sin(bearing_rad)};
  return world;
}

DetectorConfig PlainOpenCv() {
  DetectorConfig c;
  c.fast = c.subpixel_refinement = c.low_contrast_recovery = c.small_marker_upscale = c.roi_tracking = false;
  return c;
}

TEST(RenderedMarkers, RangeWithinTwoPercentAndBearingWithinHalfADegreeFromHalfAMetreToThree) {
  int cells = 0;
  for (double range_m = 0.5; range_m <= 3.0 + 1e-9; range_m += 0.5) {
    for (double bearing_deg : {-30.0, -15.0, 0.0, 15.0, 30.0}) {
      const double bearing = bearing_deg * M_PI / 180;
      const datasets::SimulationConfig world = OneMarker(range_m, bearing, 0.25, 400);
      const auto views = datasets::VisibleMarkers(world, {});
      if (views.size() != 1 || !views[0].whole_in_frame) continue;
      ++cells;
      const camera::CameraRenderer renderer(world);
      for (uint64_t frame = 0; frame < 4; ++frame) {
        MarkerDetector detector({});
        datasets::CameraFrameRecord record;
        record.index = frame;  // a different noise draw each frame
        const std::vector<Detection> found = detector.Detect(renderer.Render(record));
        ASSERT_EQ(found.size(), 1u) << range_m << " m, " << bearing_deg << " deg, frame " << frame;
        const auto m = MeasureMarker(found[0], 0.25, renderer.Calibration(), OpticalMount(0, 0, 0.25, 0), {});
        ASSERT_TRUE(m);
        EXPECT_LT(std::abs(m->range_m - range_m) / range_m, 0.02) << range_m << " m, " << bearing_deg << " deg";
        EXPECT_LT(std::abs(m->bearing_rad - bearing) * 180 / M_PI, 0.5) << range_m << " m, " << bearing_deg << " deg";
        EXPECT_NEAR(m->position_m.z(), 0.25, 0.05);  // the marker's centre at camera height
      }
    }
  }
  EXPECT_GE(cells, 22);  // the near ones at +-30 deg do not fit in the frame
}

TEST(RenderedMarkers, TenCentimetreMarkersAtThreeMetresAreFoundInNinetyPercentOfFrames) {
  int found = 0, frames = 0, plain_found = 0;
  for (double bearing_deg : {-20.0, 0.0, 20.0}) {
    const camera::CameraRenderer renderer(OneMarker(3.0, bearing_deg * M_PI / 180, 0.1, 500));
    MarkerDetector detector({}), plain(PlainOpenCv());
    for (uint64_t frame = 0; frame < 10; ++frame) {
      datasets::CameraFrameRecord record;
      record.index = frame;
      const cv::Mat image = renderer.Render(record);
      detector.Reset();  // each frame on its own: no help from tracking
      found += detector.Detect(image).size() == 1;
      plain_found += plain.Detect(image).size() == 1;
      ++frames;
    }
  }
  std::printf("0.1 m markers at 3 m (16 px a side): ddslam %d of %d frames, plain detectMarkers %d\n", found, frames,
              plain_found);
  EXPECT_GE(found, frames * 9 / 10);
}

// The tutorial photo's six DICT_6X6_250 markers.
const std::set<int> kPhotoIds = {23, 40, 62, 98, 124, 203};

int Recall(MarkerDetector& detector, const cv::Mat& grey) {
  int n = 0;
  for (const Detection& d : detector.Detect(grey)) n += kPhotoIds.count(d.id);
  return n;
}

TEST(Photos, EveryMarkerOfTheTutorialPhotoAndRecallUnderDarkBlurAndNoise) {
  const cv::Mat photo = cv::imread(SourcePath("tests/data/aruco/singlemarkersoriginal.jpg"), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(photo.empty());
  MarkerDetector detector({});
  std::set<int> ids;
  for (const Detection& d : detector.Detect(photo)) ids.insert(d.id);
  EXPECT_EQ(ids, kPhotoIds);

  // Degraded versions: dim light (a gain, then the sensor's noise at the new exposure), motion
  // and focus blur, strong noise.
  const auto degrade = [&photo](double gain, double blur_sigma_px, double noise_sigma) {
    cv::Mat out;
    photo.convertTo(out, CV_32F, gain);
    if (blur_sigma_px > 0) cv::GaussianBlur(out, out, cv::Size(0, 0), blur_sigma_px);
    cv::Mat noise(photo.size(), CV_32F);
    cv::RNG(7).fill(noise, cv::RNG::NORMAL, 0, noise_sigma);
    out += noise;
    out.convertTo(out, CV_8U);
    return out;
  };
  struct Case {
    const char* name;
    double gain, blur, noise;
    int at_least;
  };
  int ours_total = 0, plain_total = 0;
  for (const Case& c : {Case{"x0.3 brightness", 0.3, 0, 2, 6}, Case{"x0.15 brightness + noise 3", 0.15, 0, 3, 5},
                        Case{"x0.1 brightness + noise 2", 0.1, 0, 2, 4}, Case{"blur sigma 1.5 px", 1, 1.5, 2, 6},
                        Case{"blur sigma 2.5 px", 1, 2.5, 2, 3}, Case{"noise sigma 15", 1, 0, 15, 6},
                        Case{"noise sigma 30", 1, 0, 30, 3}}) {
    const cv::Mat image = degrade(c.gain, c.blur, c.noise);
    MarkerDetector ours({}), plain(PlainOpenCv());
    const int r_ours = Recall(ours, image), r_plain = Recall(plain, image);
    std::printf("%-28s ddslam %d/6, plain detectMarkers %d/6\n", c.name, r_ours, r_plain);
    EXPECT_GE(r_ours, c.at_least) << c.name;
    ours_total += r_ours;
    plain_total += r_plain;
  }
  EXPECT_GE(ours_total, plain_total);
}

TEST(Photos, TheGridBoardWithItsOwnDictionaryFileGivesEveryOneOfItsIds) {
  // The tutorial's 5 x 7 board uses a custom 6x6 dictionary of 35 markers (tutorial_dict.yml).
  DetectorConfig config;
  config.dictionary = LoadDictionary(SourcePath("tests/data/aruco/tutorial_dict.yml"));
  ASSERT_EQ(config.dictionary->bytesList.rows, 35);
  MarkerDetector detector(config);
  std::set<int> ids;
  for (const Detection& d :
       detector.Detect(cv::imread(SourcePath("tests/data/aruco/gboriginal.png"), cv::IMREAD_GRAYSCALE))) {
    ids.insert(d.id);
  }
  EXPECT_EQ(ids.size(), 35u);
  EXPECT_EQ(*ids.begin(), 0);
  EXPECT_EQ(*ids.rbegin(), 34);
  EXPECT_THROW(ReadDictionaryFile(SourcePath("tests/data/aruco/tutorial_camera_params.yml")), std::runtime_error);
  EXPECT_THROW(ReadDictionaryFile("/nonexistent/dict.yml"), std::runtime_error);
}

TEST(Measurement, RangeSigmaGrowsWithTheSquareOfTheRangeAboveItsFloor) {
  SightingNoiseModel noise;
  noise.min_range_sigma_m = 0;
  double near[4], far[4];
  SightingCovariance(2.0, 0.25, 500, noise, near);
  SightingCovariance(4.0, 0.25, 500, noise, far);
  EXPECT_NEAR(far[0] / near[0], 16.0, 1e-9);  // variance: (r^2)^2
  EXPECT_NEAR(std::sqrt(near[0]), 4.0 / (500 * 0.25) * 0.5 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(std::sqrt(near[3]), std::max(0.25 / 500, noise.min_bearing_sigma_rad), 1e-12);
  SightingNoiseModel floors;  // defaults: 1 cm and 3 mrad floors
  SightingCovariance(0.3, 0.25, 500, floors, near);
  EXPECT_DOUBLE_EQ(near[0], 0.01 * 0.01);
  EXPECT_EQ(near[1], 0.0);
}

TEST(Measurement, TheOpticalAxisPointsAlongTheMountsYaw) {
  const Eigen::Isometry3d mount = OpticalMount(0.1, 0.2, 0.3, M_PI / 2);
  const Eigen::Vector3d ahead = mount * Eigen::Vector3d(0, 0, 1);  // 1 m along the optical axis
  EXPECT_NEAR(ahead.x(), 0.1, 1e-12);
  EXPECT_NEAR(ahead.y(), 1.2, 1e-12);
  EXPECT_NEAR(ahead.z(), 0.3, 1e-12);
  const Eigen::Vector3d right = mount * Eigen::Vector3d(1, 0, 0);  // optical x: the camera's right
  EXPECT_NEAR(right.x(), 1.1, 1e-12);
  const Eigen::Vector3d down = mount * Eigen::Vector3d(0, 1, 0);
  EXPECT_NEAR(down.z(), -0.7, 1e-12);
}

TEST(Detector, FramesWithNothingInThemAreSafe) {
  MarkerDetector detector({});
  EXPECT_TRUE(detector.Detect(cv::Mat()).empty());
  EXPECT_TRUE(detector.Detect(cv::Mat(1, 1, CV_8UC1, cv::Scalar(0))).empty());
  EXPECT_TRUE(detector.Detect(cv::Mat(3, 500, CV_8UC1, cv::Scalar(9))).empty());
  EXPECT_TRUE(detector.Detect(cv::Mat(480, 640, CV_8UC1, cv::Scalar(128))).empty());
  cv::Mat noise(480, 640, CV_8UC1);
  cv::RNG(3).fill(noise, cv::RNG::UNIFORM, 0, 256);
  EXPECT_TRUE(detector.Detect(noise).empty());
  EXPECT_TRUE(detector.Detect(cv::Mat(480, 640, CV_8UC3)).empty());  // not grey: refused
}

TEST(Dictionaries, NamesMapToOpenCvsAndUnknownNamesAreRefused) {
  EXPECT_EQ(DictionaryId("DICT_6X6_250"), cv::aruco::DICT_6X6_250);
  EXPECT_EQ(DictionaryId("DICT_APRILTAG_36h11"), cv::aruco::DICT_APRILTAG_36h11);
  EXPECT_FALSE(DictionaryId("DICT_6X6_251"));
  EXPECT_EQ(DictionarySize(cv::aruco::DICT_6X6_250), 250);
  EXPECT_NE(DictionaryNames().find("DICT_4X4_50"), std::string::npos);
}

}  // namespace
}  // namespace ddslam::aruco
