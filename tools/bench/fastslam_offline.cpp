// fastslam_offline: runs the FastSLAM core directly over an MRCLAM robot (no DDS) and prints the
// ATE against the motion-capture ground truth and the landmark RMSE after Kabsch alignment. For
// tuning and for checking the core apart from the pipeline.
//   fastslam_offline DATASET_DIR [--robot N] [--particles M] [--seed S] [--alphas a1,a2,a3,a4]
//                    [--q range_var,bearing_var] [--tum OUT]
#include <chrono>
#include <cstdio>
#include <sstream>

#include "datasets/mrclam.hpp"
#include "eval/landmarks.hpp"
#include "eval/trajectory_metrics.hpp"
#include "fastslam/fast_slam.hpp"

namespace {

std::vector<double> Numbers(const std::string& text) {
  std::vector<double> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) out.push_back(std::stod(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ddslam;
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: fastslam_offline DATASET_DIR [--robot N] [--particles M] [--seed S] "
                 "[--alphas a,b,c,d] [--q r,b] [--tum OUT]\n");
    return 2;
  }
  datasets::MrclamOptions options;
  fastslam::FastSlamConfig config;
  config.particles = 100;
  std::string tum;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--robot")
      options.robot = std::stoi(value);
    else if (flag == "--particles")
      config.particles = std::stoi(value);
    else if (flag == "--seed")
      config.seed = std::stoull(value);
    else if (flag == "--tum")
      tum = value;
    else if (flag == "--gate")
      config.outlier_gate_mahalanobis2 = std::stod(value);
    else if (flag == "--init-var")
      config.initial_landmark_variance_m2 = std::stod(value);
    else if (flag == "--alphas") {
      const auto a = Numbers(value);
      for (size_t k = 0; k < 4 && k < a.size(); ++k) config.alphas[k] = a[k];
    } else if (flag == "--q") {
      const auto q = Numbers(value);
      config.range_variance_m2 = q.at(0);
      config.bearing_variance_rad2 = q.at(1);
    }
  }
  try {
    const datasets::MrclamLog log = datasets::ReadMrclam(argv[1], options);
    fastslam::FastSlam slam(config);
    eval::Trajectory estimate, dead_reckoning;
    std::vector<double> step_ms;
    for (const auto& record : log.records) {
      const auto start = std::chrono::steady_clock::now();
      if (const auto* o = std::get_if<datasets::OdometryRecord>(&record)) {
        slam.Predict(o->pose);
        dead_reckoning.push_back({o->stamp_s, o->pose});
        estimate.push_back({o->stamp_s, slam.MeanPose()});  // as the process publishes on /pose
      } else if (const auto* l = std::get_if<datasets::LandmarkRecord>(&record)) {
        std::vector<fastslam::Observation> z;
        for (const auto& s : l->sightings) z.push_back({static_cast<uint32_t>(s.id), s.range_m, s.bearing_rad});
        slam.Update(z);
      }
      step_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    eval::Trajectory truth;
    for (const auto& g : log.ground_truth) truth.push_back({g.stamp_s, g.pose});
    if (!tum.empty()) eval::WriteTum(tum, estimate);
    const auto ate = eval::EvaluateAte(estimate, truth);
    const auto ate_dr = eval::EvaluateAte(dead_reckoning, truth);
    eval::LandmarkPositions mapped, reference;
    slam.best().landmarks.ForEach([&](uint32_t id, const fastslam::LandmarkEstimate& e) {
      mapped[static_cast<int>(id)] = {e.mean.x(), e.mean.y()};
    });
    for (const auto& [id, p] : log.landmarks) reference[id] = p;
    const auto lm = eval::EvaluateLandmarks(mapped, reference);
    std::sort(step_ms.begin(), step_ms.end());
    std::printf(
        "robot %d, %d particles: ATE %.3f m (dead reckoning %.3f m), landmarks %zu RMSE %.3f m, "
        "resamples %zu, step median %.3f ms\n",
        options.robot, config.particles, ate.rmse_m, ate_dr.rmse_m, lm.matched, lm.rmse_m, slam.resample_count(),
        step_ms[step_ms.size() / 2]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fastslam_offline: %s\n", e.what());
    return 3;
  }
}
