// fastslam_offline: runs the FastSLAM core directly over a dataset with landmarks (an MRCLAM robot,
// no DDS) with the process's own configuration, and prints the ATE against the ground truth and
// the landmark RMSE after Kabsch alignment. For tuning, for the seed/particle tables of
// docs/accuracy.md (tools/fastslam_accuracy.sh), and for checking the core apart from the pipeline.
//   fastslam_offline DATASET [--robot N] [--tum OUT] [--landmarks OUT.csv] [--config config/fastslam.yaml]
//                    [--set fastslam.particles=1000] [--set fastslam.seed=3] ...
// --landmarks writes the best particle's final map, one landmark a line, with the nearest true
// landmark after the trajectory's alignment (for looking at what association ml made of the data).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "datasets/dataset.hpp"
#include "eval/landmarks.hpp"
#include "eval/trajectory_metrics.hpp"
#include "fastslam/fast_slam.hpp"
#include "node_config.hpp"
#include "runtime/component.hpp"

namespace {

using namespace ddslam;

// association ml: what was associated (over every particle) and the final map's landmarks.
std::string AssociationLine(const fastslam::FastSlam& slam, const eval::LandmarkResult& lm) {
  const fastslam::AssociationStats& a = slam.association_stats();
  if (a.associated + a.new_landmarks == 0) return "";
  char line[320];
  std::snprintf(
      line, sizeof line,
      "association: %llu sightings associated, %llu of them to a landmark of another id (%.2f %%), %llu new "
      "landmarks, %llu removed (p_D %.2f); final map %zu landmarks, %zu paired, %zu unpaired\n",
      static_cast<unsigned long long>(a.associated), static_cast<unsigned long long>(a.label_mismatches),
      a.associated ? 100.0 * static_cast<double>(a.label_mismatches) / static_cast<double>(a.associated) : 0.0,
      static_cast<unsigned long long>(a.new_landmarks), static_cast<unsigned long long>(a.removed_landmarks),
      slam.detection_probability(), slam.best().landmarks.size(), lm.matched, lm.only_estimate);
  return line;
}

// The best particle's landmarks, each with the nearest true landmark once moved into the truth's frame.
void WriteLandmarks(const std::string& out, const fastslam::FastSlam& slam, const eval::LandmarkPositions& truth,
                    const grid::Pose2& alignment) {
  std::ofstream f(out);
  f << "key,x_m,y_m,observations,existence,label,nearest_true_id,distance_m\n";
  slam.best().landmarks.ForEach([&](uint32_t key, const fastslam::LandmarkEstimate& e) {
    const grid::Point2 q = grid::Transform(alignment, {e.mean.x(), e.mean.y()});
    int nearest = -1;
    double nearest_m = INFINITY;
    for (const auto& [id, p] : truth) {
      const double d = std::hypot(p.x_m - q.x_m, p.y_m - q.y_m);
      if (d < nearest_m) nearest = id, nearest_m = d;
    }
    f << key << ',' << q.x_m << ',' << q.y_m << ',' << e.observations << ',' << e.existence << ',' << e.label << ','
      << nearest << ',' << nearest_m << '\n';
  });
  if (!f) throw datasets::DatasetError(out + ": cannot be written");
}

int RunOffline(const fastslam::NodeConfig& config, const std::string& path, int robot, const std::string& tum,
               const std::string& landmarks_out) {
  datasets::DatasetOptions options;
  options.robot = robot;
  const datasets::Dataset data = datasets::ReadDataset(path, datasets::DetectFormat(path), options);
  fastslam::FastSlam slam(config.core);
  eval::Trajectory estimate, dead_reckoning;
  std::vector<double> step_ms;
  for (const auto& record : data.records) {
    const auto start = std::chrono::steady_clock::now();
    if (const auto* o = std::get_if<datasets::OdometryRecord>(&record)) {
      slam.Predict(o->pose);
      dead_reckoning.push_back({o->stamp_s, o->pose});
      estimate.push_back({o->stamp_s, slam.MeanPose()});  // as the process publishes on /pose
    } else if (const auto* l = std::get_if<datasets::LandmarkRecord>(&record)) {
      std::vector<fastslam::Observation> z;
      for (const auto& s : l->sightings) z.push_back({static_cast<uint32_t>(s.id), s.range_m, s.bearing_rad});
      slam.Update(z);
    } else {
      continue;
    }
    step_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  if (step_ms.empty()) throw datasets::DatasetError(path + ": no odometry or landmark records");
  eval::Trajectory truth;
  for (const auto& g : data.ground_truth) truth.push_back({g.stamp_s, g.pose});
  if (!tum.empty()) eval::WriteTum(tum, estimate);
  const auto ate = eval::EvaluateAte(estimate, truth);
  const auto ate_dr = eval::EvaluateAte(dead_reckoning, truth);
  eval::LandmarkPositions mapped, reference;
  slam.best().landmarks.ForEach([&](uint32_t id, const fastslam::LandmarkEstimate& e) {
    mapped[static_cast<int>(id)] = {e.mean.x(), e.mean.y()};
  });
  for (const auto& [id, p] : data.landmarks) reference[id] = p;
  // association ml names its landmarks itself: paired by position after the trajectory's alignment.
  const bool own_ids = config.core.association == fastslam::Association::kMaximumLikelihood;
  const auto lm = own_ids ? eval::EvaluateLandmarksByPosition(mapped, reference, ate.alignment)
                          : eval::EvaluateLandmarks(mapped, reference);
  if (!landmarks_out.empty()) WriteLandmarks(landmarks_out, slam, reference, ate.alignment);
  std::sort(step_ms.begin(), step_ms.end());
  std::printf(
      "robot %d, %d particles, seed %llu: ATE %.3f m (dead reckoning %.3f m), landmarks %zu RMSE %.3f m, "
      "resamples %zu, step median %.3f ms\n%s",
      robot, config.core.particles, static_cast<unsigned long long>(config.core.seed), ate.rmse_m, ate_dr.rmse_m,
      lm.matched, lm.rmse_m, slam.resample_count(), step_ms[step_ms.size() / 2], AssociationLine(slam, lm).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int robot = 1;
  std::string tum, landmarks_out;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--robot" && i + 1 < argc) {
      robot = std::atoi(argv[++i]);
    } else if (a == "--tum" && i + 1 < argc) {
      tum = argv[++i];
    } else if (a == "--landmarks" && i + 1 < argc) {
      landmarks_out = argv[++i];
    } else {
      args.push_back(argv[i]);
    }
  }
  return RunComponent<fastslam::NodeConfig>(
      static_cast<int>(args.size()), args.data(),
      {"fastslam_offline", "Runs the FastSLAM core over a landmark dataset and prints ATE and landmark RMSE.",
       "DATASET", fastslam::LoadNodeConfig, [&](fastslam::NodeConfig& config, ComponentContext& context) {
         if (context.arguments().size() != 1) throw ConfigError("expected one DATASET");
         try {
           return RunOffline(config, context.arguments()[0], robot, tum, landmarks_out);
         } catch (const datasets::DatasetError& e) {
           std::fprintf(stderr, "fastslam_offline: %s\n", e.what());
           return static_cast<int>(kExitBadInput);
         }
       }});
}
