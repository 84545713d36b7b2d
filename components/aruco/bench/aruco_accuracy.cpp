// Range and bearing accuracy of the aruco core on rendered single markers (the simulated camera):
// for each distance and bearing, the detection rate over noisy frames and the median range and
// bearing errors. Prints a table (docs/aruco.md quotes it).
//   aruco_accuracy [--size-m 0.25] [--max-m 6] [--frames 20] [--brightness 1] [--turn-radps W]
//                  [--plain | --no-extras | --no-clahe | --not-fast]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "aruco/marker_detector.hpp"
#include "aruco/marker_measurement.hpp"
#include "camera/camera_renderer.hpp"

namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  double size_m = 0.25, max_m = 6.0, brightness = 1.0, blur_radps = 0.0;
  int frames = 20;
  bool plain = false, slow = false, extras = true, clahe = true;
  int refine = -1, window = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&] { return i + 1 < argc ? std::atof(argv[++i]) : 0.0; };
    if (a == "--size-m") size_m = next();
    if (a == "--max-m") max_m = next();
    if (a == "--frames") frames = static_cast<int>(next());
    if (a == "--brightness") brightness = next();
    if (a == "--turn-radps") blur_radps = next();
    if (a == "--plain") plain = true;  // OpenCV's default detector parameters, no extra passes
    if (a == "--not-fast") slow = true;
    if (a == "--no-extras") extras = false;  // the fast detector without its extra passes
    if (a == "--no-clahe") clahe = false;
    if (a == "--refine") refine = static_cast<int>(next());
    if (a == "--window") window = static_cast<int>(next());
  }
  using namespace ddslam;
  std::printf("marker %.2f m, 640x480, f 500 px, brightness %.2f, noise 2 grey levels, %d frames per cell%s\n", size_m,
              brightness, frames, plain ? ", plain detectMarkers" : "");
  std::printf("%8s %8s %9s %12s %14s\n", "range_m", "bear_deg", "detected", "range_err_%", "bearing_err_deg");
  for (double range = 0.5; range <= max_m + 1e-9; range += 0.5) {
    for (double bearing_deg : {-30.0, 0.0, 30.0}) {
      datasets::SimulationConfig world;
      world.camera.enabled = true;
      world.camera.brightness = brightness;
      world.camera.motion_blur = blur_radps > 0;
      world.markers.size_m = size_m;
      world.markers.max_view_angle_rad = 1.5;
      const double b = bearing_deg * M_PI / 180;
      world.landmarks[7] = {range * std::cos(b), range * std::sin(b)};  // a post: faces the camera
      const auto views = datasets::VisibleMarkers(world, {});
      if (views.empty() || !views[0].whole_in_frame) {
        std::printf("%8.1f %8.0f %9s\n", range, bearing_deg, "not_whole_in_view");
        continue;
      }
      camera::CameraRenderer renderer(world);
      aruco::DetectorConfig config;
      if (plain) {
        config.fast = config.low_contrast_recovery = config.small_marker_upscale = config.roi_tracking = false;
        config.subpixel_refinement = false;
      }
      if (slow) config.fast = false;
      if (!extras) config.low_contrast_recovery = config.small_marker_upscale = config.roi_tracking = false;
      if (!clahe) config.low_contrast_recovery = false;
      if (refine >= 0) config.subpixel_refinement = refine > 0;
      if (window > 0) config.fast_threshold_window_px = window;
      aruco::MarkerDetector detector(config);
      std::vector<double> range_errors, bearing_errors;
      int seen = 0;
      for (int f = 0; f < frames; ++f) {
        datasets::CameraFrameRecord record;
        record.index = static_cast<uint64_t>(f);
        record.true_angular_radps = blur_radps;
        detector.Reset();
        const cv::Mat image = renderer.Render(record);
        for (const auto& d : detector.Detect(image)) {
          if (d.id != 7) continue;
          const auto m =
              aruco::MeasureMarker(d, size_m, renderer.Calibration(), aruco::OpticalMount(0, 0, 0.25, 0), {});
          if (!m) continue;
          ++seen;
          range_errors.push_back(std::abs(m->range_m - range) / range * 100);
          bearing_errors.push_back(std::abs(grid::WrapAngle(m->bearing_rad - b)) * 180 / M_PI);
        }
      }
      std::printf("%8.1f %8.0f %8.0f%% %12.2f %14.3f\n", range, bearing_deg, 100.0 * seen / frames,
                  Median(range_errors), Median(bearing_errors));
    }
  }
  return 0;
}
