// Image message conversions (see image_messages.hpp).
#include "image_messages.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "runtime/msg_conversions.hpp"

namespace ddslam::camera {
namespace {

// Width and height from a PNG's IHDR or a JPEG's start-of-frame segment, read before decoding;
// {0, 0} when neither is found.
std::pair<uint32_t, uint32_t> DeclaredSize(const std::vector<uint8_t>& b) {
  const auto be16 = [&b](size_t i) { return static_cast<uint32_t>(b[i] << 8 | b[i + 1]); };
  const auto be32 = [&](size_t i) { return be16(i) << 16 | be16(i + 2); };
  if (b.size() >= 24 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') return {be32(16), be32(20)};
  if (b.size() < 4 || b[0] != 0xFF || b[1] != 0xD8) return {0, 0};
  for (size_t i = 2; i + 9 < b.size();) {
    if (b[i] != 0xFF) return {0, 0};
    const uint8_t marker = b[i + 1];
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) return {be16(i + 7), be16(i + 5)};
    i += 2 + be16(i + 2);
  }
  return {0, 0};
}

}  // namespace

std::string ToGrey(const sensor_msgs::msg::dds_::Image_& m, cv::Mat& grey) {
  int channels = 0, conversion = -1;
  const std::string& e = m.encoding();
  if (e == "mono8" || e == "8UC1") {
    channels = 1;
  } else if (e == "bgr8" || e == "8UC3") {
    channels = 3, conversion = cv::COLOR_BGR2GRAY;
  } else if (e == "rgb8") {
    channels = 3, conversion = cv::COLOR_RGB2GRAY;
  } else if (e == "bgra8") {
    channels = 4, conversion = cv::COLOR_BGRA2GRAY;
  } else if (e == "rgba8") {
    channels = 4, conversion = cv::COLOR_RGBA2GRAY;
  } else {
    return "encoding '" + e.substr(0, 32) + "' is not mono8, bgr8, rgb8, bgra8 or rgba8";
  }
  if (m.width() == 0 || m.height() == 0)
    return "empty image (" + std::to_string(m.width()) + "x" + std::to_string(m.height()) + ")";
  if (m.width() > kMaxImageSidePx || m.height() > kMaxImageSidePx) {
    return "image " + std::to_string(m.width()) + "x" + std::to_string(m.height()) + " is larger than " +
           std::to_string(kMaxImageSidePx) + " px a side";
  }
  const uint64_t row_bytes = static_cast<uint64_t>(m.width()) * static_cast<uint64_t>(channels);
  if (m.step() < row_bytes) {
    return "step " + std::to_string(m.step()) + " is less than width x channels = " + std::to_string(row_bytes);
  }
  const uint64_t needed = static_cast<uint64_t>(m.step()) * m.height();
  if (m.data().size() != needed) {
    return "data holds " + std::to_string(m.data().size()) + " bytes but step x height = " + std::to_string(needed);
  }
  const cv::Mat view(static_cast<int>(m.height()), static_cast<int>(m.width()), CV_8UC(channels),
                     const_cast<uint8_t*>(m.data().data()), m.step());
  if (conversion < 0) {
    view.copyTo(grey);
  } else {
    cv::cvtColor(view, grey, conversion);
  }
  return "";
}

std::string ToGrey(const sensor_msgs::msg::dds_::CompressedImage_& m, cv::Mat& grey) {
  if (m.data().empty()) return "empty compressed image";
  const std::string& f = m.format();
  const bool known = f.find("jpeg") != std::string::npos || f.find("jpg") != std::string::npos ||
                     f.find("png") != std::string::npos || f.empty();
  if (!known) return "compressed format '" + f.substr(0, 32) + "' is not jpeg or png";
  // The header's size is checked before decoding: a few bytes claiming a huge image are refused.
  const auto [width, height] = DeclaredSize(m.data());
  if (width == 0 || height == 0) return "compressed data has no readable JPEG or PNG header";
  if (width > kMaxImageSidePx || height > kMaxImageSidePx) {
    return "compressed image claims " + std::to_string(width) + "x" + std::to_string(height) + ", larger than " +
           std::to_string(kMaxImageSidePx) + " px a side";
  }
  const std::vector<uint8_t>& d = m.data();
  const bool is_jpeg = d[0] == 0xFF && d[1] == 0xD8;
  if (is_jpeg && !(d[d.size() - 2] == 0xFF && d[d.size() - 1] == 0xD9)) {
    return "truncated JPEG (" + std::to_string(d.size()) + " bytes, no end-of-image marker)";
  }
  try {
    const cv::Mat bytes(1, static_cast<int>(m.data().size()), CV_8UC1, const_cast<uint8_t*>(m.data().data()));
    grey = cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& ex) {
    return std::string("undecodable compressed image: ") + ex.err.substr(0, 80);
  }
  if (grey.empty()) return "undecodable compressed image (" + std::to_string(m.data().size()) + " bytes)";
  if (grey.cols > static_cast<int>(kMaxImageSidePx) || grey.rows > static_cast<int>(kMaxImageSidePx)) {
    return "decoded image is larger than " + std::to_string(kMaxImageSidePx) + " px a side";
  }
  return "";
}

sensor_msgs::msg::dds_::Image_ ToImageMsg(const cv::Mat& image, double stamp_s, const std::string& frame_id) {
  sensor_msgs::msg::dds_::Image_ m;
  m.header().stamp(msgs::ToTime(stamp_s));
  m.header().frame_id(frame_id);
  m.height(static_cast<uint32_t>(image.rows));
  m.width(static_cast<uint32_t>(image.cols));
  m.encoding(image.channels() == 1 ? "mono8" : "bgr8");
  m.is_bigendian(0);
  m.step(static_cast<uint32_t>(image.cols * image.channels()));
  std::vector<uint8_t> data(static_cast<size_t>(m.step()) * m.height());
  for (int r = 0; r < image.rows; ++r) {
    std::copy(image.ptr<uint8_t>(r), image.ptr<uint8_t>(r) + m.step(), data.begin() + static_cast<long>(r) * m.step());
  }
  m.data(std::move(data));
  return m;
}

sensor_msgs::msg::dds_::CompressedImage_ ToCompressedMsg(const cv::Mat& image, double stamp_s,
                                                         const std::string& frame_id, int quality, bool png) {
  sensor_msgs::msg::dds_::CompressedImage_ m;
  m.header().stamp(msgs::ToTime(stamp_s));
  m.header().frame_id(frame_id);
  std::vector<uint8_t> bytes;
  if (png) {
    cv::imencode(".png", image, bytes);
  } else {
    cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, quality});
  }
  m.format(png ? "png" : "jpeg");
  m.data(std::move(bytes));
  return m;
}

sensor_msgs::msg::dds_::CameraInfo_ ToCameraInfoMsg(const CameraCalibration& c, double stamp_s,
                                                    const std::string& frame_id) {
  sensor_msgs::msg::dds_::CameraInfo_ m;
  m.header().stamp(msgs::ToTime(stamp_s));
  m.header().frame_id(frame_id);
  m.width(static_cast<uint32_t>(c.width_px));
  m.height(static_cast<uint32_t>(c.height_px));
  m.distortion_model(c.distortion_model);
  m.d(c.d);
  m.k(c.k);
  m.r(c.r);
  m.p(c.p);
  return m;
}

std::string FromCameraInfoMsg(const sensor_msgs::msg::dds_::CameraInfo_& m, CameraCalibration& c) {
  if (m.k()[0] == 0 && m.k()[4] == 0) return "the camera is uncalibrated (K is all zero)";
  if (m.d().size() > 16) return "distortion has " + std::to_string(m.d().size()) + " coefficients";
  if (m.width() > kMaxImageSidePx || m.height() > kMaxImageSidePx) return "image size out of range";
  CameraCalibration out;
  out.width_px = static_cast<int>(m.width());
  out.height_px = static_cast<int>(m.height());
  out.k = m.k();
  out.r = m.r();
  out.p = m.p();
  out.d = m.d();
  out.distortion_model = m.distortion_model().substr(0, 64);
  if (out.d.empty() && out.distortion_model.empty()) out.distortion_model = "plumb_bob";
  // Binning and ROI are not supported: a full-resolution calibration is assumed.
  if (m.binning_x() > 1 || m.binning_y() > 1) return "binned camera_info (binning_x/y > 1) is not supported";
  const std::string problem = CheckCalibration(out);
  if (!problem.empty()) return problem;
  c = out;
  return "";
}

}  // namespace ddslam::camera
