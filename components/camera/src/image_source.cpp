// Frame sources (see image_source.hpp).
#include "camera/image_source.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <stdexcept>

#include "common/monotonic_clock.hpp"

namespace ddslam::camera {
namespace {

// The frames of a folder, in name order, stamped by a stamps file or a rate.
class FolderSource : public ImageSource {
 public:
  FolderSource(const std::string& folder, const SourceSettings& s) : folder_(folder), settings_(s) {
    names_ = ListImages(folder);
    rate_hz_ = s.fps > 0 ? s.fps : 10.0;
    if (!s.stamps_file.empty()) ReadStamps(s.stamps_file);
  }
  std::optional<Frame> Next() override {
    while (next_ < names_.size() || (settings_.loop && !names_.empty())) {
      if (next_ == names_.size()) next_ = 0, ++laps_;
      const size_t i = next_++;
      Frame f;
      f.name = names_[i];
      f.image = cv::imread(folder_ + "/" + names_[i], cv::IMREAD_UNCHANGED);
      if (f.image.empty() || f.image.depth() != CV_8U ||
          (f.image.channels() != 1 && f.image.channels() != 3 && f.image.channels() != 4)) {
        error_ = folder_ + "/" + names_[i] + ": not an 8-bit grey or colour image OpenCV can read; skipped";
        continue;
      }
      if (f.image.channels() == 4) cv::cvtColor(f.image, f.image, cv::COLOR_BGRA2BGR);
      const double lap_s = static_cast<double>(names_.size()) / rate_hz_;
      f.stamp_s = stamps_.empty() ? settings_.start_stamp_s + static_cast<double>(i) / rate_hz_ + laps_ * lap_s
                                  : stamps_[i] + laps_ * (stamps_.back() - stamps_.front() + 1.0 / rate_hz_);
      return f;
    }
    return std::nullopt;
  }
  double PacingFps() const override { return rate_hz_; }
  std::string Describe() const override {
    return "folder " + folder_ + " (" + std::to_string(names_.size()) + " images" +
           (stamps_.empty() ? ", " + std::to_string(rate_hz_) + " Hz)"
                            : ", stamps from " + settings_.stamps_file + ")");
  }

 private:
  // One stamp per line (in name order) or "NAME STAMP" lines; every image needs one.
  void ReadStamps(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open the stamps file");
    std::vector<std::pair<std::string, double>> named;
    std::vector<double> plain;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      std::string a, b;
      fields >> a >> b;
      const std::string number_text = b.empty() ? a : b;
      char* end = nullptr;
      const double stamp = std::strtod(number_text.c_str(), &end);
      if (end == number_text.c_str() || *end != '\0' || !std::isfinite(stamp) || stamp < 0) {
        throw std::runtime_error(path + ":" + std::to_string(number) + ": expected 'STAMP' or 'NAME STAMP' (seconds)");
      }
      if (b.empty()) {
        plain.push_back(stamp);
      } else {
        named.emplace_back(a, stamp);
      }
    }
    if (!named.empty()) {
      for (const std::string& name : names_) {
        const auto it = std::find_if(named.begin(), named.end(), [&name](const auto& p) { return p.first == name; });
        if (it == named.end()) throw std::runtime_error(path + ": no stamp for " + name);
        stamps_.push_back(it->second);
      }
    } else {
      if (plain.size() != names_.size()) {
        throw std::runtime_error(path + ": " + std::to_string(plain.size()) + " stamps for " +
                                 std::to_string(names_.size()) + " images");
      }
      stamps_ = plain;
    }
    for (size_t i = 1; i < stamps_.size(); ++i) {
      if (stamps_[i] < stamps_[i - 1]) throw std::runtime_error(path + ": stamps go back at " + names_[i]);
    }
  }

  std::string folder_;
  SourceSettings settings_;
  std::vector<std::string> names_;
  std::vector<double> stamps_;
  double rate_hz_ = 10;
  size_t next_ = 0;
  int laps_ = 0;
};

// A video file or a V4L2 device through cv::VideoCapture.
class CaptureSource : public ImageSource {
 public:
  CaptureSource(const std::string& path, bool device, const SourceSettings& s)
      : path_(path), device_(device), settings_(s) {
    if (device) {
      capture_.open(path, cv::CAP_V4L2);
      if (capture_.isOpened()) {
        if (!s.pixel_format.empty() && s.pixel_format.size() == 4) {
          capture_.set(cv::CAP_PROP_FOURCC, cv::VideoWriter::fourcc(s.pixel_format[0], s.pixel_format[1],
                                                                    s.pixel_format[2], s.pixel_format[3]));
        }
        if (s.width_px > 0) capture_.set(cv::CAP_PROP_FRAME_WIDTH, s.width_px);
        if (s.height_px > 0) capture_.set(cv::CAP_PROP_FRAME_HEIGHT, s.height_px);
        if (s.fps > 0) capture_.set(cv::CAP_PROP_FPS, s.fps);
      }
    } else {
      if (access(path.c_str(), R_OK) != 0)
        throw std::runtime_error(path + ": cannot open the video file (no such file)");
      capture_.open(path);
    }
    if (!capture_.isOpened()) {
      throw std::runtime_error(path + ": cannot open the " + std::string(device ? "V4L2 device" : "video file"));
    }
    fps_ = capture_.get(cv::CAP_PROP_FPS);
    if (!(fps_ > 0) || !std::isfinite(fps_)) fps_ = s.fps > 0 ? s.fps : 30.0;
  }
  std::optional<Frame> Next() override {
    Frame f;
    if (!capture_.read(f.image) || f.image.empty()) {
      if (!device_ && settings_.loop && frames_ > 0) {
        capture_.set(cv::CAP_PROP_POS_FRAMES, 0);
        if (capture_.read(f.image) && !f.image.empty()) return Stamp(std::move(f));
      }
      error_ = path_ + (device_ ? ": the device stopped delivering frames" : ": end of the video");
      return std::nullopt;
    }
    return Stamp(std::move(f));
  }
  double PacingFps() const override { return device_ ? 0.0 : fps_; }
  std::string Describe() const override {
    return std::string(device_ ? "V4L2 device " : "video ") + path_ + " (" +
           std::to_string(static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH))) + "x" +
           std::to_string(static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT))) + ", " + std::to_string(fps_) +
           " fps)";
  }

 private:
  // A device's frame is stamped when it is read (the system clock, as ROS camera drivers do); a
  // video's frames on its own clock from start_stamp_s, continuing across laps.
  std::optional<Frame> Stamp(Frame f) {
    f.name = std::to_string(frames_);
    f.stamp_s = device_ ? WallSeconds() : settings_.start_stamp_s + static_cast<double>(frames_) / fps_;
    ++frames_;
    if (f.image.channels() == 4) cv::cvtColor(f.image, f.image, cv::COLOR_BGRA2BGR);
    return f;
  }

  std::string path_;
  bool device_;
  SourceSettings settings_;
  cv::VideoCapture capture_;
  double fps_ = 30;
  size_t frames_ = 0;
};

}  // namespace

std::unique_ptr<ImageSource> OpenImageSource(const std::string& source, const SourceSettings& settings) {
  const auto starts = [&source](const char* prefix) { return source.rfind(prefix, 0) == 0; };
  if (starts("device:")) return std::make_unique<CaptureSource>(source.substr(7), true, settings);
  if (starts("video:")) return std::make_unique<CaptureSource>(source.substr(6), false, settings);
  if (starts("folder:")) return std::make_unique<FolderSource>(source.substr(7), settings);
  if (IsDirectory(source)) return std::make_unique<FolderSource>(source, settings);
  if (starts("/dev/")) return std::make_unique<CaptureSource>(source, true, settings);
  return std::make_unique<CaptureSource>(source, false, settings);
}

}  // namespace ddslam::camera
