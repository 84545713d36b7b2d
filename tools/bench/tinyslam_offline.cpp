// tinyslam_offline: runs the tinySLAM core directly over a CARMEN or CoreSLAM log (no DDS) and,
// given the Kuemmerle relations, scores the trajectory. For tuning and for checking the core's
// accuracy apart from the pipeline; `ddslam run` measures the same through the real processes.
//   tinyslam_offline LOG [RELATIONS] [--config tinyslam.yaml] [--set tinyslam.map.resolution_m=0.1]
//                    [--tum OUT] [--pgm OUT]
// CoreSLAM logs: odometry from the wheel ticks with the exp2.dat robot's geometry (DiffDriveConfig).
#include <chrono>
#include <cstdio>
#include <iostream>

#include "datasets/dataset.hpp"
#include "eval/relations.hpp"
#include "node_config.hpp"
#include "odometry/kinematics.hpp"
#include "runtime/component.hpp"
#include "tinyslam/tiny_slam.hpp"

int main(int argc, char** argv) {
  using ddslam::tinyslam::NodeConfig;
  std::string tum_out, pgm_out;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::string(argv[i]) == "--tum" && i + 1 < argc) {
      tum_out = argv[++i];
    } else if (std::string(argv[i]) == "--pgm" && i + 1 < argc) {
      pgm_out = argv[++i];
    } else {
      args.push_back(argv[i]);
    }
  }
  return ddslam::RunComponent<NodeConfig>(
      static_cast<int>(args.size()), args.data(),
      {"tinyslam_offline", "Runs the tinySLAM core over a CARMEN or CoreSLAM log and prints the relations error.",
       "LOG [RELATIONS]", ddslam::tinyslam::LoadNodeConfig, [&](NodeConfig& config, ddslam::ComponentContext& context) {
         const auto& arguments = context.arguments();
         if (arguments.empty() || arguments.size() > 2) throw ddslam::ConfigError("expected LOG [RELATIONS]");
         const auto log = ddslam::datasets::ReadDataset(arguments[0], ddslam::datasets::DetectFormat(arguments[0]));
         ddslam::odometry::WheelOdometry wheels{ddslam::odometry::DiffDriveConfig{}};
         double score_sum = 0;
         size_t corrected = 0;
         ddslam::tinyslam::TinySlam slam(config.core);
         ddslam::eval::Trajectory trajectory;
         std::vector<double> times_ms;
         ddslam::grid::Pose2 odom;
         for (const auto& record : log.records) {
           if (const auto* o = std::get_if<ddslam::datasets::OdometryRecord>(&record)) {
             odom = o->pose;
             continue;
           }
           if (const auto* t = std::get_if<ddslam::datasets::WheelTicksRecord>(&record)) {
             odom = wheels.Update(t->left_ticks, t->right_ticks);
             continue;
           }
           const auto* laser = std::get_if<ddslam::datasets::LaserRecord>(&record);
           if (laser == nullptr) continue;
           ddslam::tinyslam::Scan scan = *laser;
           scan.mount = config.laser_mount;
           const auto start = std::chrono::steady_clock::now();
           const bool scans_alone = config.core.motion.source == ddslam::tinyslam::MotionSource::kScans;
           const auto update = scans_alone ? slam.AddScanAlone(scan, config.pairing.deskew) : slam.AddScan(scan, odom);
           times_ms.push_back(
               std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
           if (update.accepted) trajectory.push_back({laser->stamp_s, update.pose});
           score_sum += update.match_score;
           corrected += update.corrected;
         }
         if (!tum_out.empty()) ddslam::eval::WriteTum(tum_out, trajectory);
         if (!pgm_out.empty() && slam.map() != nullptr) {  // a quick look at the map (rows top-down)
           const auto* g = slam.map();
           FILE* f = std::fopen(pgm_out.c_str(), "wb");
           std::fprintf(f, "P5 %d %d 255\n", g->width(), g->height());
           for (int y = g->height() - 1; y >= 0; --y) {
             for (int x = 0; x < g->width(); ++x) {
               std::fputc(static_cast<int>(255 * (1.0f - g->Probability({x, y}))), f);
             }
           }
           std::fclose(f);
         }
         std::sort(times_ms.begin(), times_ms.end());
         std::printf("scans %zu, corrected %zu, mean match score %.4f\n", trajectory.size(), corrected,
                     trajectory.empty() ? 0.0 : score_sum / static_cast<double>(times_ms.size()));
         std::printf("scan time median %.3f ms p95 %.3f ms\n", times_ms[times_ms.size() / 2],
                     times_ms[times_ms.size() * 95 / 100]);
         if (arguments.size() < 2) return 0;
         const auto r = ddslam::eval::EvaluateRelations(trajectory, ddslam::eval::ReadRelations(arguments[1]));
         std::printf("relations %zu (exact %zu, outside %zu)\n", r.translation_m.count, r.translation_exact_m.count,
                     r.outside);
         std::printf("translation_m %.4f +- %.4f  rotation_deg %.3f +- %.3f\n", r.translation_m.mean,
                     r.translation_m.stddev, r.rotation_deg.mean, r.rotation_deg.stddev);
         std::printf("exact translation_m %.4f +- %.4f  rotation_deg %.3f +- %.3f\n", r.translation_exact_m.mean,
                     r.translation_exact_m.stddev, r.rotation_exact_deg.mean, r.rotation_exact_deg.stddev);
         return 0;
       }});
}
