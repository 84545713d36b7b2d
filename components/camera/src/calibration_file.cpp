// Calibration files (see calibration_file.hpp).
#include "camera/calibration_file.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <opencv2/core.hpp>
#include <sstream>

namespace ddslam::camera {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& key, const std::string& problem) {
  throw CalibrationError(path + ": " + key + ": " + problem);
}

// A ROS matrix entry {rows, cols, data} with the expected shape (rows x cols == data size).
std::vector<double> RosMatrix(const YAML::Node& root, const std::string& path, const std::string& key, int rows,
                              int cols, bool required) {
  const YAML::Node m = root[key];
  if (!m) {
    if (required) Fail(path, key, "missing");
    return {};
  }
  if (!m.IsMap() || !m["data"] || !m["data"].IsSequence()) Fail(path, key, "expected {rows, cols, data: [...]}");
  std::vector<double> data;
  try {
    data = m["data"].as<std::vector<double>>();
  } catch (const YAML::Exception&) {
    Fail(path, key + ".data", "expected numbers");
  }
  const int r = m["rows"] ? m["rows"].as<int>(-1) : -1, c = m["cols"] ? m["cols"].as<int>(-1) : -1;
  if (r < 0 || c < 0) Fail(path, key, "rows and cols must be non-negative integers");
  if (static_cast<size_t>(r) * static_cast<size_t>(c) != data.size()) {
    Fail(path, key,
         std::to_string(r) + "x" + std::to_string(c) + " but data holds " + std::to_string(data.size()) + " numbers");
  }
  if (rows > 0 && (r != rows || c != cols)) {
    Fail(path, key,
         "expected " + std::to_string(rows) + "x" + std::to_string(cols) + ", got " + std::to_string(r) + "x" +
             std::to_string(c));
  }
  return data;
}

template <size_t N>
void CopyInto(const std::vector<double>& from, std::array<double, N>& to) {
  if (from.size() == N) std::copy(from.begin(), from.end(), to.begin());
}

CameraCalibration LoadRos(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    Fail(path, "line " + std::to_string(e.mark.line + 1), e.msg);
  }
  if (!root.IsMap()) Fail(path, "(top level)", "expected a camera_info mapping");
  CameraCalibration c;
  try {
    c.width_px = root["image_width"] ? root["image_width"].as<int>() : 0;
    c.height_px = root["image_height"] ? root["image_height"].as<int>() : 0;
    if (root["camera_name"]) c.camera_name = root["camera_name"].as<std::string>();
    if (root["distortion_model"]) c.distortion_model = root["distortion_model"].as<std::string>();
  } catch (const YAML::Exception&) {
    Fail(path, "image_width/image_height", "expected integers");
  }
  if (!root["image_width"] || !root["image_height"]) Fail(path, "image_width", "missing (image_width, image_height)");
  CopyInto(RosMatrix(root, path, "camera_matrix", 3, 3, true), c.k);
  c.d = RosMatrix(root, path, "distortion_coefficients", 0, 0, false);
  CopyInto(RosMatrix(root, path, "rectification_matrix", 3, 3, false), c.r);
  const std::vector<double> p = RosMatrix(root, path, "projection_matrix", 3, 4, false);
  if (p.empty()) {
    c.FillProjectionFromIntrinsics();
  } else {
    CopyInto(p, c.p);
  }
  return c;
}

// An OpenCV FileStorage matrix as doubles, row-major; empty when the key is absent.
std::vector<double> OpenCvMatrix(const cv::FileStorage& fs, const std::string& path, const std::string& key) {
  const cv::FileNode node = fs[key];
  if (node.empty()) return {};
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception&) {
    Fail(path, key, "expected an !!opencv-matrix");
  }
  if (m.empty()) Fail(path, key, "expected an !!opencv-matrix");
  cv::Mat d;
  m.convertTo(d, CV_64F);
  d = d.reshape(1, 1);
  return {d.begin<double>(), d.end<double>()};
}

CameraCalibration LoadOpenCv(const std::string& path) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) Fail(path, "(file)", "OpenCV cannot parse it");
  } catch (const cv::Exception& e) {
    Fail(path, "(file)", "not OpenCV FileStorage YAML: " + std::string(e.err));
  }
  CameraCalibration c;
  const std::vector<double> k = OpenCvMatrix(fs, path, "camera_matrix");
  if (k.empty()) Fail(path, "camera_matrix", "missing");
  if (k.size() != 9) Fail(path, "camera_matrix", "expected 3x3, got " + std::to_string(k.size()) + " numbers");
  CopyInto(k, c.k);
  c.d = OpenCvMatrix(fs, path, "distortion_coefficients");
  if (c.d.size() > 5 && c.d.size() != 8) {
    Fail(path, "distortion_coefficients", "expected 4, 5 or 8 numbers, got " + std::to_string(c.d.size()));
  }
  if (c.d.size() == 8) c.distortion_model = "rational_polynomial";
  if (!fs["image_width"].empty()) c.width_px = static_cast<int>(fs["image_width"]);
  if (!fs["image_height"].empty()) c.height_px = static_cast<int>(fs["image_height"]);
  c.FillProjectionFromIntrinsics();
  return c;
}

}  // namespace

CameraCalibration LoadCalibrationFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CalibrationError(path + ": cannot open the calibration file");
  std::string first;
  std::getline(in, first);
  const bool opencv = first.rfind("%YAML:1.", 0) == 0 || first.rfind("%YAML 1.0", 0) == 0;
  CameraCalibration c = opencv ? LoadOpenCv(path) : LoadRos(path);
  if (const std::string problem = CheckCalibration(c); !problem.empty()) Fail(path, "calibration", problem);
  return c;
}

void SaveRosCalibration(const CameraCalibration& c, const std::string& path) {
  std::ostringstream out;
  out.precision(17);
  const auto matrix = [&out](const char* key, int rows, int cols, const double* data, size_t n) {
    out << key << ":\n  rows: " << rows << "\n  cols: " << cols << "\n  data: [";
    for (size_t i = 0; i < n; ++i) out << (i ? ", " : "") << data[i];
    out << "]\n";
  };
  out << "image_width: " << c.width_px << "\nimage_height: " << c.height_px
      << "\ncamera_name: " << (c.camera_name.empty() ? "camera" : c.camera_name) << "\n";
  matrix("camera_matrix", 3, 3, c.k.data(), 9);
  out << "distortion_model: " << c.distortion_model << "\n";
  matrix("distortion_coefficients", 1, static_cast<int>(c.d.size()), c.d.data(), c.d.size());
  matrix("rectification_matrix", 3, 3, c.r.data(), 9);
  matrix("projection_matrix", 3, 4, c.p.data(), 12);
  std::ofstream file(path);
  file << out.str();
  if (!file.flush()) throw CalibrationError(path + ": cannot write the calibration file");
}

}  // namespace ddslam::camera
