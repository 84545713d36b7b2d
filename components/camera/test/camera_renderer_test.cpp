// The simulated camera: what it sees (in front, facing it, not behind a wall), its ground truth,
// deterministic frames, and the world-file errors it names.
#include "camera/camera_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/config.hpp"

namespace ddslam::camera {
namespace {

datasets::SimulationConfig WorldWithWall() {
  datasets::SimulationConfig w;
  w.camera.enabled = true;
  w.walls = {{{2.0, -1.0}, {2.0, 1.0}}};  // a wall 2 m ahead, across the view
  w.landmarks[1] = {1.5, 0.0};            // a post in front of the wall
  w.landmarks[2] = {3.0, 0.0};            // behind the wall
  w.landmarks[3] = {1.99, 0.5};           // on the wall, facing the camera
  w.markers.facing_rad[3] = M_PI;
  w.landmarks[4] = {1.99, -0.5};  // on the wall, facing away
  w.markers.facing_rad[4] = 0.0;
  w.landmarks[5] = {-1.0, 0.0};  // behind the camera
  return w;
}

TEST(SimulatedCamera, SeesWhatIsInFrontFacingItAndNotBehindAWall) {
  const std::vector<datasets::MarkerView> views = VisibleMarkers(WorldWithWall(), {});
  std::vector<int> ids;
  for (const datasets::MarkerView& v : views) ids.push_back(v.id);
  EXPECT_EQ(ids, (std::vector<int>{3, 1}));  // farthest first
  const datasets::MarkerView& post = views[1];
  EXPECT_NEAR(post.truth.range_m, 1.5, 1e-12);
  EXPECT_NEAR(post.truth.bearing_rad, 0.0, 1e-12);
  EXPECT_EQ(post.truth.id, 1);
  EXPECT_TRUE(post.whole_in_frame);
  // The post's black square, 0.25 m at 1.5 m with f = 500: 83.3 px a side around the centre.
  EXPECT_NEAR(post.corners_px[1][0] - post.corners_px[0][0], 500 * 0.25 / 1.5, 1e-9);
  EXPECT_NEAR((post.corners_px[0][0] + post.corners_px[1][0]) / 2, 319.5, 1e-9);
  EXPECT_LT(post.corners_px[0][1], post.corners_px[3][1]);  // top above bottom
  EXPECT_NEAR(views[0].truth.bearing_rad, std::atan2(0.5, 1.99), 1e-12);
}

TEST(SimulatedCamera, FramesAreDeterministicAndTheirNoiseDiffersFromFrameToFrame) {
  const CameraRenderer renderer(WorldWithWall());
  datasets::CameraFrameRecord a, b;
  b.index = 1;
  const cv::Mat a1 = renderer.Render(a), a2 = renderer.Render(a), b1 = renderer.Render(b);
  ASSERT_EQ(a1.type(), CV_8UC1);
  EXPECT_EQ(a1.cols, 640);
  EXPECT_EQ(cv::norm(a1, a2, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a1, b1, cv::NORM_L1), 0);
  // The post's marker is drawn: its black border around the centre at (319.5, 239.5).
  EXPECT_LT(a1.at<uint8_t>(239 - 40, 319), 40);
  // Dimmer with a lower brightness; a turning robot blurs.
  datasets::SimulationConfig dim = WorldWithWall();
  dim.camera.brightness = 0.3;
  EXPECT_LT(cv::mean(CameraRenderer(dim).Render(a))[0], 0.4 * cv::mean(a1)[0]);
  datasets::CameraFrameRecord turning;
  turning.true_angular_radps = 2.0;  // 2 rad/s x 10 ms x 500 px = 10 px of blur
  cv::Mat sharp_edges, blurred_edges;
  cv::Sobel(a1, sharp_edges, CV_32F, 1, 0);
  cv::Sobel(renderer.Render(turning), blurred_edges, CV_32F, 1, 0);
  EXPECT_LT(cv::norm(blurred_edges, cv::NORM_INF), 0.5 * cv::norm(sharp_edges, cv::NORM_INF));  // the steepest edge
}

TEST(SimulatedCamera, WorldFileErrorsNameTheKey) {
  const auto error_of = [](const std::string& yaml) {
    ConfigTree tree;
    tree.LoadText(yaml, "world.yaml");
    try {
      const datasets::SimulationConfig c = datasets::LoadSimulationConfig(tree);
      CameraRenderer renderer(c);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    } catch (const datasets::DatasetError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string base = "simulation:\n  robot:\n    waypoints: [1, 1]\n";
  EXPECT_NE(error_of(base + "  landmarks:\n    \"3\": [1, 2, 3, 4]\n").find("simulation.landmarks.3"),
            std::string::npos);
  EXPECT_NE(error_of(base + "  camera:\n    width_px: 5\n").find("simulation.camera.width_px"), std::string::npos);
  EXPECT_NE(error_of(base + "  markers:\n    dictionary: DICT_9X9\n").find("simulation.markers.dictionary"),
            std::string::npos);
  EXPECT_NE(error_of(base + "  markers:\n    dictionary: DICT_4X4_50\n  landmarks:\n    \"60\": [1, 2]\n")
                .find("simulation.landmarks.60"),
            std::string::npos);
  EXPECT_EQ(error_of(base + "  camera:\n    enabled: true\n  landmarks:\n    \"6\": [1, 2, 0.5]\n"), "");
}

TEST(SimulatedCamera, AWorldWithACameraEmitsFramesWithTheirGroundTruthInsteadOfSightings) {
  datasets::SimulationConfig w = WorldWithWall();
  w.waypoints = {{1.0, 0.0}};
  w.speed_mps = 0.0;
  w.duration_s = 2.0;
  const datasets::SimulationOutput out = datasets::Simulate(w);
  size_t frames = 0, sightings = 0;
  for (const datasets::Record& r : out.records) {
    sightings += std::holds_alternative<datasets::LandmarkRecord>(r);
    if (const auto* f = std::get_if<datasets::CameraFrameRecord>(&r)) {
      EXPECT_EQ(f->index, frames++);
      ASSERT_EQ(f->visible.size(), 2u);
    }
  }
  EXPECT_EQ(frames, 11u);  // 5 Hz over 2 s, both ends
  EXPECT_EQ(sightings, 0u);
}

}  // namespace
}  // namespace ddslam::camera
