#pragma once
// Where camera frames come from: a V4L2 device (cv::VideoCapture with the V4L2 backend), a video
// file, or a folder of images (sorted by name; stamps from a rate or a stamps file).
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "camera/image_files.hpp"

namespace ddslam::camera {

// One frame: 8-bit BGR (3 channels) or grey (1 channel), and its stamp.
struct Frame {
  cv::Mat image;
  double stamp_s = 0;  // data time: the folder's or video's clock; the system clock for a device
  std::string name;    // file name (folders) or frame number
};

// What a source may be asked for (a device honours what it can; files ignore size and rate).
struct SourceSettings {
  int width_px = 0;  // 0: the device's default
  int height_px = 0;
  double fps = 0;            // device rate; for folders the stamp rate (0: 10 Hz unless a stamps file)
  std::string pixel_format;  // V4L2 fourcc, e.g. MJPG or YUYV ("" : the device's default)
  std::string stamps_file;   // folders: one stamp (s) per line, or "NAME STAMP" lines
  double start_stamp_s = 0;  // folders and videos: the first frame's stamp (when no stamps file)
  bool loop = false;         // files: start again at the end
};

// A source of frames; Next() returns nullopt at the end (files) or when a device read fails.
class ImageSource {
 public:
  virtual ~ImageSource() = default;
  virtual std::optional<Frame> Next() = 0;
  // The frame rate to pace by (files), 0 for live devices (they pace themselves).
  virtual double PacingFps() const = 0;
  virtual std::string Describe() const = 0;
  // The last problem (a device that went away, an unreadable image), "" if none.
  virtual std::string error() const { return error_; }

 protected:
  std::string error_;
};

// "device:/dev/video0", "video:FILE", "folder:DIR", or a bare path (a directory is a folder, a
// /dev/ path a device, anything else a video). Throws std::runtime_error naming the source.
std::unique_ptr<ImageSource> OpenImageSource(const std::string& source, const SourceSettings& settings);

}  // namespace ddslam::camera
