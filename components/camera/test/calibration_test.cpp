// Calibration files of both formats, their errors, and the checks the FastSLAM paper's authors needed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "camera/calibration_file.hpp"

namespace ddslam::camera {
namespace {

std::string SourcePath(const std::string& relative) {
  const char* root = std::getenv("DDSLAM_SOURCE_DIR");
  return std::string(root != nullptr ? root : ".") + "/" + relative;
}

std::string WriteTemp(const std::string& text) {
  std::string path = ::testing::TempDir() + "calibration_XXXXXX.yaml";
  const int fd = mkstemps(path.data(), 5);
  EXPECT_GE(fd, 0);
  close(fd);
  std::ofstream(path) << text;
  return path;
}

// What camera_calibration writes (ROS camera_info YAML).
const char* kRosFile = R"(image_width: 640
image_height: 480
camera_name: narrow_stereo
camera_matrix:
  rows: 3
  cols: 3
  data: [452.5, 0, 317.7, 0, 456.8, 277.8, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.12, -1.08, 0.0001, -0.0005, 2.95]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [452.5, 0, 317.7, 0, 0, 456.8, 277.8, 0, 0, 0, 1, 0]
)";

std::string ErrorOf(const std::string& path) {
  try {
    LoadCalibrationFile(path);
  } catch (const CalibrationError& e) {
    return e.what();
  }
  return "";
}

TEST(CalibrationFile, ReadsTheRosCameraInfoYaml) {
  const CameraCalibration c = LoadCalibrationFile(WriteTemp(kRosFile));
  EXPECT_EQ(c.width_px, 640);
  EXPECT_EQ(c.height_px, 480);
  EXPECT_EQ(c.camera_name, "narrow_stereo");
  EXPECT_DOUBLE_EQ(c.fx(), 452.5);
  EXPECT_DOUBLE_EQ(c.cy(), 277.8);
  ASSERT_EQ(c.d.size(), 5u);
  EXPECT_DOUBLE_EQ(c.d[4], 2.95);
  EXPECT_DOUBLE_EQ(c.p[6], 277.8);
}

TEST(CalibrationFile, ReadsBothOpenCvTutorialFiles) {
  // tutorial_camera_params.yml has no image size; tutorial_camera_charuco.yml has one.
  const CameraCalibration params = LoadCalibrationFile(SourcePath("tests/data/aruco/tutorial_camera_params.yml"));
  EXPECT_NEAR(params.fx(), 628.158, 1e-9);
  EXPECT_NEAR(params.cx(), 324.099, 1e-9);
  EXPECT_EQ(params.width_px, 0);
  EXPECT_EQ(params.d.size(), 5u);
  const CameraCalibration charuco = LoadCalibrationFile(SourcePath("tests/data/aruco/tutorial_camera_charuco.yml"));
  EXPECT_EQ(charuco.width_px, 640);
  EXPECT_EQ(charuco.height_px, 480);
  EXPECT_NEAR(charuco.fy(), 456.76707935146891, 1e-9);
  EXPECT_NEAR(charuco.d[4], 2.9542589406810080, 1e-12);
  EXPECT_DOUBLE_EQ(charuco.p[0], charuco.fx());  // P = [K | 0]
}

TEST(CalibrationFile, WritesWhatItReads) {
  CameraCalibration c = LoadCalibrationFile(SourcePath("tests/data/aruco/tutorial_camera_charuco.yml"));
  const std::string path = WriteTemp("");
  SaveRosCalibration(c, path);
  const CameraCalibration back = LoadCalibrationFile(path);
  EXPECT_EQ(back.k, c.k);
  EXPECT_EQ(back.d, c.d);
  EXPECT_EQ(back.p, c.p);
  EXPECT_EQ(back.width_px, 640);
}

TEST(CalibrationFile, ErrorsNameTheFileAndTheKey) {
  const std::string missing = ErrorOf("/nonexistent/camera.yaml");
  EXPECT_NE(missing.find("/nonexistent/camera.yaml"), std::string::npos) << missing;

  std::string text = kRosFile;
  text.replace(text.find("rows: 3\n  cols: 3\n  data: [452.5"), 7, "rows: 2");
  std::string path = WriteTemp(text);
  std::string e = ErrorOf(path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("camera_matrix"), std::string::npos) << e;

  text = kRosFile;
  text.erase(text.find("image_width: 640\n"), 17);
  e = ErrorOf(WriteTemp(text));
  EXPECT_NE(e.find("image_width"), std::string::npos) << e;

  text = kRosFile;
  text.replace(text.find("data: [452.5, 0, 317.7"), 22, "data: [452.5, 0, 917.7");  // cx beyond 640
  e = ErrorOf(WriteTemp(text));
  EXPECT_NE(e.find("principal point"), std::string::npos) << e;

  text = kRosFile;
  text.replace(text.find("data: [452.5, 0, 317.7"), 12, "data: [-45.5");
  e = ErrorOf(WriteTemp(text));
  EXPECT_NE(e.find("focal lengths must be positive"), std::string::npos) << e;

  e =
      ErrorOf(WriteTemp("%YAML:1.0\ndistortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 1\n   dt: d\n"
                        "   data: [ 0.1 ]\n"));
  EXPECT_NE(e.find("camera_matrix: missing"), std::string::npos) << e;

  e = ErrorOf(WriteTemp("image_width: [oops\n"));
  EXPECT_NE(e.find("line"), std::string::npos) << e;
}

TEST(CalibrationChecks, AFrameSizeMismatchNamesBothSizes) {
  CameraCalibration c = IdealCalibration(640, 480, 500, 500, 319.5, 239.5);
  EXPECT_EQ(CheckFrameSize(c, 640, 480), "");
  const std::string w = CheckFrameSize(c, 1280, 720);
  EXPECT_NE(w.find("640x480"), std::string::npos) << w;
  EXPECT_NE(w.find("1280x720"), std::string::npos) << w;
  c.width_px = c.height_px = 0;  // unknown size: nothing to compare
  EXPECT_EQ(CheckFrameSize(c, 1280, 720), "");
  c = IdealCalibration(640, 480, 500, 500, 319.5, 239.5);
  c.d = {0.1, 0.2, 0.3};
  EXPECT_NE(CheckCalibration(c).find("5 coefficients"), std::string::npos);
}

}  // namespace
}  // namespace ddslam::camera
