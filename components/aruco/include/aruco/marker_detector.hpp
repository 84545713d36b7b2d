#pragma once
// The ArUco detector: OpenCV 4.6 contrib's detectMarkers with settings chosen by measurement
// (docs/aruco.md), plus what the FastSLAM paper's detector lacked: a second look at small
// candidates through upscaled crops, a contrast-equalised pass for dim frames, and tracking regions
// around the markers of the last frames.
#include <array>
#include <cstdint>
#include <map>
#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace ddslam::aruco {

// How the detector searches (the `aruco.detector` keys).
struct DetectorConfig {
  // A predefined dictionary or one read from a file (aruco/dictionary.hpp: LoadDictionary).
  cv::Ptr<cv::aruco::Dictionary> dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250);
  // Sub-pixel corners: cv::cornerSubPix on the full-resolution frame after every pass, with a
  // window that grows with the marker (a tenth of its side, 2 to 6 px).
  bool subpixel_refinement = true;
  // OpenCV's defaults threshold the frame with windows of 3, 13 and 23 px (three passes); "fast"
  // uses one window (fast_threshold_window_px): measured 2.5x faster at no loss of recall on the
  // rendered and photographed markers (docs/aruco.md). OpenCV's ArUco3 search was measured too
  // and dropped: it loses every marker under 16 px a side.
  bool fast = true;
  int fast_threshold_window_px = 13;
  // Dim frames: when the grey level's standard deviation is below low_contrast_stddev, the frame is
  // searched again after CLAHE (contrast-limited adaptive histogram equalisation).
  bool low_contrast_recovery = true;
  double low_contrast_stddev = 30;
  // Second look: candidates the full pass found but could not decode, with sides up to twice
  // small_marker_side_px (at most max_upscaled_candidates a frame, largest first), are searched
  // again in a crop of their own with threshold windows of 13 and 23 px, upscaled so a side under
  // small_marker_side_px becomes that size (small, far markers; blurred ones).
  bool small_marker_upscale = true;
  double small_marker_side_px = 24;
  int max_upscaled_candidates = 4;
  // Tracking: a marker seen in the last track_frames frames but missing now is searched for in
  // an (upscaled) crop around its last corners.
  bool roi_tracking = true;
  int track_frames = 5;
};

// One decoded marker: id and its corners (top-left, top-right, bottom-right, bottom-left of the
// marker as printed), sub-pixel, in the frame's pixels.
struct Detection {
  int id = 0;
  std::array<cv::Point2f, 4> corners;
  enum class Pass { kFull, kContrast, kUpscaled, kTracked } pass = Pass::kFull;
};

// Searches grey frames; keeps the last frames' markers for tracking (one instance per camera).
class MarkerDetector {
 public:
  explicit MarkerDetector(const DetectorConfig& config);
  std::vector<Detection> Detect(const cv::Mat& grey);
  // Forgets the tracked markers (a new camera stream).
  void Reset() { tracks_.clear(); }

  // How often each extra pass ran and what it found (the node's status and the benchmarks).
  struct Counters {
    uint64_t frames = 0, contrast_passes = 0, upscaled_crops = 0, tracked_crops = 0;
    uint64_t found_full = 0, found_contrast = 0, found_upscaled = 0, found_tracked = 0;
  };
  const Counters& counters() const { return counters_; }

 private:
  // detectMarkers on `image`; decoded markers appended to `out` (ids not already there), the
  // rejected candidates returned.
  std::vector<std::vector<cv::Point2f>> Search(const cv::Mat& image, Detection::Pass pass, std::vector<Detection>& out,
                                               const cv::Point2f& offset = {}, float scale = 1.0f);
  // Searches the crop `box` of `grey`, upscaled so a side of `side_px` becomes small_marker_side_px.
  size_t SearchCrop(const cv::Mat& grey, cv::Rect box, double side_px, Detection::Pass pass,
                    std::vector<Detection>& out);

  // Sub-pixel corners of every detection, on the full frame.
  void Refine(const cv::Mat& grey, std::vector<Detection>& found) const;

  DetectorConfig config_;
  cv::Ptr<cv::aruco::Dictionary> dictionary_;
  cv::Ptr<cv::aruco::DetectorParameters> full_, crop_;
  cv::Ptr<cv::CLAHE> clahe_;
  struct Track {
    std::array<cv::Point2f, 4> corners;
    int missed = 0;
  };
  std::map<int, Track> tracks_;
  Counters counters_;
};

// The marker's side in pixels (mean of its four sides).
double SidePixels(const std::array<cv::Point2f, 4>& corners);

}  // namespace ddslam::aruco
