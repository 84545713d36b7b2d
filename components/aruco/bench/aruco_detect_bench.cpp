// Frames per second of the aruco detector at 640x480 with 0, 1 and 6 markers, against plain
// cv::aruco::detectMarkers with OpenCV's default parameters on the same frames (the baseline, in
// the same run): tools/bench_aruco.sh prints the ratios.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <opencv2/aruco.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "aruco/marker_detector.hpp"
#include "camera/camera_renderer.hpp"

namespace {

using namespace ddslam;

std::string SourcePath(const std::string& relative) {
  const char* root = std::getenv("DDSLAM_SOURCE_DIR");
  return std::string(root != nullptr ? root : ".") + "/" + relative;
}

// 0: a rendered room view with no marker; 1: one rendered 0.25 m marker at 2 m; 6: the tutorial photo.
const cv::Mat& Frame(int markers) {
  static const cv::Mat frames[3] = {
      [] {
        datasets::SimulationConfig world;
        world.camera.enabled = true;
        world.walls = {{{3, -3}, {3, 3}}, {{-1, 2}, {3, 2}}};
        return camera::CameraRenderer(world).Render({});
      }(),
      [] {
        datasets::SimulationConfig world;
        world.camera.enabled = true;
        world.walls = {{{3, -3}, {3, 3}}};
        world.landmarks[7] = {2.0, 0.3};
        return camera::CameraRenderer(world).Render({});
      }(),
      cv::imread(SourcePath("tests/data/aruco/singlemarkersoriginal.jpg"), cv::IMREAD_GRAYSCALE)};
  return frames[markers == 0 ? 0 : (markers == 1 ? 1 : 2)];
}

void PlainDetectMarkers(benchmark::State& state) {
  const cv::Mat& frame = Frame(static_cast<int>(state.range(0)));
  const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250);
  const auto parameters = cv::aruco::DetectorParameters::create();
  size_t found = 0;
  for (auto _ : state) {
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    cv::aruco::detectMarkers(frame, dictionary, corners, ids, parameters);
    found = ids.size();
  }
  state.counters["markers"] = static_cast<double>(found);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void DdslamDetector(benchmark::State& state) {
  const cv::Mat& frame = Frame(static_cast<int>(state.range(0)));
  aruco::MarkerDetector detector({});
  size_t found = 0;
  for (auto _ : state) found = detector.Detect(frame).size();
  state.counters["markers"] = static_cast<double>(found);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(PlainDetectMarkers)->Arg(0)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond)->Repetitions(5);
BENCHMARK(DdslamDetector)->Arg(0)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond)->Repetitions(5);
// --opencv-threads N: OpenCV's worker threads (1: one core; -1: OpenCV's default); the other flags are Google
// Benchmark's.
int main(int argc, char** argv) {
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--opencv-threads=", 0) == 0) {
      cv::setNumThreads(std::atoi(a.c_str() + 17));
    } else {
      rest.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(rest.size());
  benchmark::Initialize(&count, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
