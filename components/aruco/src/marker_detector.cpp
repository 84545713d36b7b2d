// The ArUco detector (see marker_detector.hpp).
#include "aruco/marker_detector.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ddslam::aruco {
namespace {

bool Contains(const std::vector<Detection>& found, int id) {
  return std::any_of(found.begin(), found.end(), [id](const Detection& d) { return d.id == id; });
}

cv::Rect BoundingBox(const std::vector<cv::Point2f>& points, double grow, const cv::Size& image) {
  cv::Rect2f box = cv::boundingRect(points);
  const float dx = static_cast<float>(box.width * grow), dy = static_cast<float>(box.height * grow);
  cv::Rect r(static_cast<int>(std::floor(box.x - dx)), static_cast<int>(std::floor(box.y - dy)),
             static_cast<int>(std::ceil(box.width + 2 * dx)) + 1, static_cast<int>(std::ceil(box.height + 2 * dy)) + 1);
  return r & cv::Rect(0, 0, image.width, image.height);
}

}  // namespace

double SidePixels(const std::array<cv::Point2f, 4>& c) {
  double sum = 0;
  for (int i = 0; i < 4; ++i) sum += cv::norm(c[static_cast<size_t>(i)] - c[static_cast<size_t>((i + 1) % 4)]);
  return sum / 4;
}

MarkerDetector::MarkerDetector(const DetectorConfig& config)
    : config_(config),
      dictionary_(config.dictionary),
      full_(cv::aruco::DetectorParameters::create()),
      crop_(cv::aruco::DetectorParameters::create()),
      clahe_(cv::createCLAHE(3.0, cv::Size(8, 8))) {
  for (const auto& p : {full_, crop_}) {
    p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;  // Refine() below
  }
  if (config.fast) {
    const int w = config.fast_threshold_window_px | 1;
    full_->adaptiveThreshWinSizeMin = w;
    full_->adaptiveThreshWinSizeMax = w;
    full_->adaptiveThreshWinSizeStep = 10;
  }
  // Crops are small and upscaled: markers may fill most of the crop; two threshold windows, 13 and
  // 23 px (measured: as much recall as OpenCV's three at two thirds of the time; 3 px adds nothing
  // on upscaled crops, 23 alone loses small markers, 13 alone blurred ones).
  crop_->minMarkerPerimeterRate = 0.1;
  crop_->maxMarkerPerimeterRate = 4.0;
  crop_->adaptiveThreshWinSizeMin = 13;
  crop_->adaptiveThreshWinSizeMax = 23;
  crop_->adaptiveThreshWinSizeStep = 10;
}

std::vector<std::vector<cv::Point2f>> MarkerDetector::Search(const cv::Mat& image, Detection::Pass pass,
                                                             std::vector<Detection>& out, const cv::Point2f& offset,
                                                             float scale) {
  std::vector<std::vector<cv::Point2f>> corners, rejected;
  std::vector<int> ids;
  if (image.cols < 16 || image.rows < 16) return rejected;  // nothing a marker fits in
  try {
    cv::aruco::detectMarkers(image, dictionary_, corners, ids,
                             pass == Detection::Pass::kFull || pass == Detection::Pass::kContrast ? full_ : crop_,
                             rejected);
  } catch (const cv::Exception&) {
    return {};  // OpenCV refusing a degenerate image: nothing found in it
  }
  for (size_t i = 0; i < ids.size(); ++i) {
    if (Contains(out, ids[i]) || corners[i].size() != 4) continue;
    Detection d;
    d.id = ids[i];
    d.pass = pass;
    for (size_t k = 0; k < 4; ++k) d.corners[k] = corners[i][k] / scale + offset;
    out.push_back(d);
  }
  return rejected;
}

size_t MarkerDetector::SearchCrop(const cv::Mat& grey, cv::Rect box, double side_px, Detection::Pass pass,
                                  std::vector<Detection>& out) {
  if (box.width < 8 || box.height < 8) return 0;
  const double factor = std::clamp(config_.small_marker_side_px / std::max(side_px, 1.0), 1.0, 4.0);
  cv::Mat crop;
  if (factor > 1.01) {
    cv::resize(grey(box), crop, cv::Size(), factor, factor, cv::INTER_CUBIC);
  } else {
    crop = grey(box);
  }
  const size_t before = out.size();
  Search(crop, pass, out, cv::Point2f(static_cast<float>(box.x), static_cast<float>(box.y)),
         static_cast<float>(factor));
  return out.size() - before;
}

void MarkerDetector::Refine(const cv::Mat& grey, std::vector<Detection>& found) const {
  if (!config_.subpixel_refinement) return;
  for (size_t i = 0; i < found.size(); ++i) {
    std::vector<cv::Point2f> corners(found[i].corners.begin(), found[i].corners.end());
    // A window of about a tenth of the side (at least 2 px, at most 6): inside the marker's
    // border cell, so only the corner's two edges are in it.
    const int half = std::clamp(static_cast<int>(SidePixels(found[i].corners) / 10), 2, 6);
    cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS, 30, 0.01));
    for (size_t k = 0; k < 4; ++k) found[i].corners[k] = corners[k];
  }
}

std::vector<Detection> MarkerDetector::Detect(const cv::Mat& grey) {
  ++counters_.frames;
  std::vector<Detection> found;
  if (grey.empty() || grey.type() != CV_8UC1 || grey.cols < 16 || grey.rows < 16) return found;
  std::vector<std::vector<cv::Point2f>> rejected = Search(grey, Detection::Pass::kFull, found);
  counters_.found_full += found.size();
  if (config_.low_contrast_recovery) {
    cv::Scalar mean, stddev;
    cv::Mat small;
    cv::resize(grey, small, cv::Size(), 0.25, 0.25, cv::INTER_NEAREST);
    cv::meanStdDev(small, mean, stddev);
    if (stddev[0] < config_.low_contrast_stddev) {
      ++counters_.contrast_passes;
      cv::Mat equalised;
      clahe_->apply(grey, equalised);
      const size_t before = found.size();
      auto more = Search(equalised, Detection::Pass::kContrast, found);
      counters_.found_contrast += found.size() - before;
      rejected.insert(rejected.end(), more.begin(), more.end());
    }
  }
  if (config_.small_marker_upscale) {
    // (side, candidate), largest first; big clutter (walls, paper) is no small marker.
    std::vector<std::pair<double, size_t>> sides;
    for (size_t i = 0; i < rejected.size(); ++i) {
      const double side = cv::arcLength(rejected[i], true) / 4;
      if (side >= 4 && side <= 2 * config_.small_marker_side_px) sides.emplace_back(side, i);
    }
    std::sort(sides.begin(), sides.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    if (sides.size() > static_cast<size_t>(config_.max_upscaled_candidates)) {
      sides.resize(static_cast<size_t>(config_.max_upscaled_candidates));
    }
    for (const auto& [side, i] : sides) {
      ++counters_.upscaled_crops;
      counters_.found_upscaled +=
          SearchCrop(grey, BoundingBox(rejected[i], 0.6, grey.size()), side, Detection::Pass::kUpscaled, found);
    }
  }
  if (config_.roi_tracking) {
    for (auto& [id, track] : tracks_) {
      if (Contains(found, id)) continue;
      ++counters_.tracked_crops;
      const std::vector<cv::Point2f> last(track.corners.begin(), track.corners.end());
      counters_.found_tracked += SearchCrop(grey, BoundingBox(last, 1.0, grey.size()), SidePixels(track.corners),
                                            Detection::Pass::kTracked, found);
    }
    for (auto it = tracks_.begin(); it != tracks_.end();) {
      if (++it->second.missed > config_.track_frames) {
        it = tracks_.erase(it);
      } else {
        ++it;
      }
    }
  }
  Refine(grey, found);
  if (config_.roi_tracking) {
    for (const Detection& d : found) tracks_[d.id] = {d.corners, 0};
  }
  return found;
}

}  // namespace ddslam::aruco
