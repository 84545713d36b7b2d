// `ddslam eval` (see eval_verbs.hpp). Exit codes: 0 done, 2 bad usage, 3 unreadable input.
#include "eval_verbs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <variant>

#include "cli_args.hpp"
#include "datasets/dataset.hpp"
#include "eval/landmarks.hpp"
#include "eval/mount_calibration.hpp"
#include "eval/scan_consistency.hpp"
#include "eval/trajectory_metrics.hpp"
#include "rosbag/bag_reader.hpp"
#include "run/scan_placement.hpp"
#include "runtime/component.hpp"
#include "verb_table.hpp"

namespace ddslam::cli {
namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

std::string Json(const eval::ErrorStats& s) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "{\"count\": %zu, \"mean\": %.6f, \"stddev\": %.6f, \"max\": %.6f}", s.count,
                s.mean, s.stddev, s.max);
  return buffer;
}

// EST.tum read, each pose composed with `--mount X,Y,YAW` when given: the poses of a frame mounted on
// the estimate's, for a reference of that frame (a CARMEN log's laser).
eval::Trajectory ReadEstimate(const std::string& path, const std::optional<grid::Pose2>& mount) {
  return mount ? eval::Mounted(eval::ReadTum(path), *mount) : eval::ReadTum(path);
}

int Ate(CliArgs& args, bool json) {
  const bool per_pose = args.Flag("--per-pose");
  const std::optional<grid::Pose2> mount = args.Pose("--mount");
  const auto files = args.Positional();
  if (files.size() != 2) throw std::invalid_argument(UsageLine("eval", "ate"));
  const auto r = eval::EvaluateAte(ReadEstimate(files[0], mount), eval::ReadTum(files[1]));
  if (json) {
    std::printf(
        "{\"metric\": \"ate\", \"pairs\": %zu, \"rmse_m\": %.6f, \"mean_m\": %.6f, \"max_m\": %.6f, "
        "\"alignment\": [%.6f, %.6f, %.6f]",
        r.pairs, r.rmse_m, r.mean_m, r.max_m, r.alignment.x_m, r.alignment.y_m, r.alignment.yaw_rad);
    if (per_pose) {
      std::printf(", \"errors_m\": [");
      for (size_t i = 0; i < r.errors_m.size(); ++i)
        std::printf("%s[%.6f, %.6f]", i ? ", " : "", r.stamps_s[i], r.errors_m[i]);
      std::printf("]");
    }
    std::printf("}\n");
  } else {
    std::printf("ATE over %zu poses (SE(2)-aligned): rmse %.4f m, mean %.4f m, max %.4f m\n", r.pairs, r.rmse_m,
                r.mean_m, r.max_m);
    if (per_pose) {
      for (size_t i = 0; i < r.errors_m.size(); ++i) std::printf("%.6f %.6f\n", r.stamps_s[i], r.errors_m[i]);
    }
  }
  return kExitOk;
}

int Rpe(CliArgs& args, bool json) {
  const double delta_m = args.Number("--delta", 1.0);
  const auto files = args.Positional();
  if (files.size() != 2) throw std::invalid_argument(UsageLine("eval", "rpe"));
  const auto r = eval::EvaluateRpe(eval::ReadTum(files[0]), eval::ReadTum(files[1]), delta_m);
  if (json) {
    std::printf(
        "{\"metric\": \"rpe\", \"delta_m\": %.6f, \"pairs\": %zu, \"translation_m_per_m\": %s, "
        "\"rotation_rad_per_m\": %s}\n",
        r.delta_m, r.pairs, Json(r.translation_m_per_m).c_str(), Json(r.rotation_rad_per_m).c_str());
  } else {
    std::printf("RPE over %zu pairs %.2f m apart: %.4f +- %.4f m/m, %.5f +- %.5f rad/m\n", r.pairs, r.delta_m,
                r.translation_m_per_m.mean, r.translation_m_per_m.stddev, r.rotation_rad_per_m.mean,
                r.rotation_rad_per_m.stddev);
  }
  return kExitOk;
}

int Relations(CliArgs& args, bool json) {
  const std::optional<grid::Pose2> mount = args.Pose("--mount");
  const auto files = args.Positional();
  if (files.size() != 2) throw std::invalid_argument(UsageLine("eval", "relations"));
  const auto r = eval::EvaluateRelations(ReadEstimate(files[0], mount), eval::ReadRelations(files[1]));
  if (json) {
    std::printf(
        "{\"metric\": \"relations\", \"outside\": %zu, \"translation_m\": %s, \"rotation_deg\": %s, "
        "\"translation_exact_m\": %s, \"rotation_exact_deg\": %s}\n",
        r.outside, Json(r.translation_m).c_str(), Json(r.rotation_deg).c_str(), Json(r.translation_exact_m).c_str(),
        Json(r.rotation_exact_deg).c_str());
  } else {
    std::printf("relations (Kuemmerle 2009), %zu relations (%zu outside the trajectory):\n", r.translation_m.count,
                r.outside);
    std::printf("  all:          translation %.4f +- %.4f m, rotation %.3f +- %.3f deg\n", r.translation_m.mean,
                r.translation_m.stddev, r.rotation_deg.mean, r.rotation_deg.stddev);
    std::printf("  pose stamps:  translation %.4f +- %.4f m, rotation %.3f +- %.3f deg (%zu relations)\n",
                r.translation_exact_m.mean, r.translation_exact_m.stddev, r.rotation_exact_deg.mean,
                r.rotation_exact_deg.stddev, r.translation_exact_m.count);
  }
  return kExitOk;
}

int Landmarks(CliArgs& args, bool json) {
  const auto files = args.Positional();
  if (files.size() != 2) throw std::invalid_argument(UsageLine("eval", "landmarks"));
  const auto r = eval::EvaluateLandmarks(eval::ReadLandmarks(files[0]), eval::ReadLandmarks(files[1]));
  if (json) {
    std::printf(
        "{\"metric\": \"landmarks\", \"matched\": %zu, \"only_estimate\": %zu, \"only_reference\": %zu, "
        "\"sse_m2\": %.6f, \"rmse_m\": %.6f, \"max_m\": %.6f, \"alignment\": [%.6f, %.6f, %.6f]}\n",
        r.matched, r.only_estimate, r.only_reference, r.sse_m2, r.rmse_m, r.max_m, r.alignment.x_m, r.alignment.y_m,
        r.alignment.yaw_rad);
  } else {
    std::printf(
        "landmarks: %zu matched (%zu only estimated, %zu only in the reference), Kabsch-aligned: "
        "SSE %.4f m^2, RMSE %.4f m, max %.4f m (alignment yaw %.2f deg)\n",
        r.matched, r.only_estimate, r.only_reference, r.sse_m2, r.rmse_m, r.max_m,
        r.alignment.yaw_rad * kDegreesPerRadian);
  }
  return kExitOk;
}

// A dataset whose scans and odometry are decoded (a bag's messages are replayed as recorded, not
// decoded: refused by name rather than misread as a CARMEN log).
// `--skip-bad-lines` skips (and counts) malformed lines, as `ddslam run` does.
datasets::Dataset ReadDecodedDataset(const std::string& path, bool skip_bad_lines) {
  if (rosbag::IsRosbag(path))
    throw std::runtime_error(path +
                             ": a rosbag2 recording; ddslam eval reads CARMEN, CoreSLAM, MRCLAM and simulated "
                             "worlds");
  datasets::DatasetOptions options;
  options.skip_bad_lines = skip_bad_lines;
  return datasets::ReadDataset(path, datasets::DetectFormat(path), options);
}

// Eq. (1) of eval/scan_consistency.hpp: the dataset's scans placed by the trajectory (interpolated at
// each scan's stamp; scans outside its span are left out and counted).
int Consistency(CliArgs& args, bool json) {
  const bool skip_bad_lines = args.Flag("--skip-bad-lines");
  eval::ConsistencyOptions options;
  options.near_m = args.Number("--near", options.near_m);
  options.cap_m = args.Number("--cap", options.cap_m);
  if (!(std::isfinite(options.near_m) && options.near_m > 0))
    throw std::invalid_argument("--near must be a distance > 0 (near_m)");
  if (!(std::isfinite(options.cap_m) && options.cap_m > 0))
    throw std::invalid_argument("--cap must be a distance > 0 (cap_m)");
  const auto files = args.Positional();
  if (files.size() != 2) throw std::invalid_argument(UsageLine("eval", "consistency"));
  const eval::Trajectory trajectory = eval::ReadTum(files[1]);
  const datasets::Dataset dataset = ReadDecodedDataset(files[0], skip_bad_lines);
  const run::Placement placed = run::PlaceScans(run::ReturnsOfScans(dataset), trajectory);
  const size_t outside = placed.outside;
  if (placed.scans.empty())
    throw std::runtime_error(files[1] + ": no pose at any scan stamp of " + files[0] + " (" + std::to_string(outside) +
                             " scans)");
  const eval::ConsistencyResult r = eval::EvaluateScanConsistency(placed.scans, options);
  if (json) {
    std::printf(
        "{\"metric\": \"consistency\", \"scans\": %zu, \"outside\": %zu, \"returns\": %zu, \"near_m\": %.6f, "
        "\"cap_m\": %.6f, \"mean_m\": %.6f}\n",
        r.scans, outside, r.returns, options.near_m, options.cap_m, r.mean_m);
  } else {
    std::printf(
        "scan consistency over %zu scans (%zu outside the trajectory), %zu returns: mean nearest-return "
        "distance %.4f m (scans within %.2f m, capped at %.2f m)\n",
        r.scans, outside, r.returns, r.mean_m, options.near_m, options.cap_m);
  }
  return kExitOk;
}

// eval/mount_calibration.hpp: the laser's mount on the base that best explains TRAJ's laser motion
// against the dataset's odometry, over the steps between TRAJ's consecutive poses.
int Mount(CliArgs& args, bool json) {
  const bool skip_bad_lines = args.Flag("--skip-bad-lines");
  const auto files = args.Positional();
  if (files.size() != 2) throw std::invalid_argument(UsageLine("eval", "mount"));
  const eval::Trajectory trajectory = eval::ReadTum(files[1]);
  const datasets::Dataset dataset = ReadDecodedDataset(files[0], skip_bad_lines);
  if (dataset.odometry != datasets::OdometryKind::kPose) {
    throw std::runtime_error(files[0] + ": its odometry carries no pose (" +
                             datasets::OdometryKindName(dataset.odometry) +
                             "); the mount needs the base's dead-reckoned pose");
  }
  eval::Trajectory odometry;
  for (const datasets::Record& record : dataset.records) {
    if (const auto* o = std::get_if<datasets::OdometryRecord>(&record)) odometry.push_back({o->stamp_s, o->pose});
  }
  std::stable_sort(odometry.begin(), odometry.end(),
                   [](const eval::StampedPose& a, const eval::StampedPose& b) { return a.stamp_s < b.stamp_s; });
  odometry.erase(
      std::unique(odometry.begin(), odometry.end(),
                  [](const eval::StampedPose& a, const eval::StampedPose& b) { return a.stamp_s == b.stamp_s; }),
      odometry.end());
  // TRAJ holds the base's poses; the laser's are those composed with the dataset's declared mount.
  const eval::Trajectory laser = eval::Mounted(trajectory, dataset.laser_mount);
  std::vector<eval::MountStep> steps;
  for (size_t i = 1; i < laser.size(); ++i) {
    const std::optional<grid::Pose2> from = eval::PoseAt(odometry, laser[i - 1].stamp_s);
    const std::optional<grid::Pose2> to = eval::PoseAt(odometry, laser[i].stamp_s);
    if (!from || !to) continue;
    steps.push_back({grid::Between(*from, *to), grid::Between(laser[i - 1].pose, laser[i].pose)});
  }
  if (steps.size() < 3) {
    throw std::runtime_error(files[1] + ": " + std::to_string(steps.size()) + " steps within the odometry of " +
                             files[0] + " (at least 3 needed)");
  }
  const eval::MountCalibration c = eval::EstimateLaserMount(steps);
  if (json) {
    std::printf(
        "{\"metric\": \"mount\", \"steps\": %zu, \"downweighted_steps\": %zu, \"turned_rad\": %.6f, "
        "\"mount\": [%.6f, %.6f, %.6f], \"sigma\": [%.6f, %.6f, %.6f], \"odometry_scale\": %.6f, "
        "\"residual_rms_m\": %.6f}\n",
        c.steps, c.downweighted_steps, c.turned_rad, c.mount.x_m, c.mount.y_m, c.mount.yaw_rad, c.sigma_x_m,
        c.sigma_y_m, c.sigma_yaw_rad, c.odometry_scale, c.residual_rms_m);
  } else {
    std::printf(
        "laser mount on %s from %zu steps (%.1f rad turned, %zu down-weighted): x %.4f +- %.4f m, y %.4f +- %.4f m, "
        "yaw %.4f +- %.4f rad; odometry scale %.4f (its distance per distance driven); residual rms %.4f m\n"
        "  replay with it: --laser-mount %.4f,%.4f,%.4f\n",
        dataset.frames.base.c_str(), c.steps, c.turned_rad, c.downweighted_steps, c.mount.x_m, c.sigma_x_m, c.mount.y_m,
        c.sigma_y_m, c.mount.yaw_rad, c.sigma_yaw_rad, c.odometry_scale, c.residual_rms_m, c.mount.x_m, c.mount.y_m,
        c.mount.yaw_rad);
  }
  return kExitOk;
}

}  // namespace

// Dispatch (verb_table.cpp) has answered --help and checked that argv[1] is a metric of the table.
int EvalMain(int argc, char** argv) {
  const std::string metric = argv[1];
  CliArgs args(argc - 1, argv + 1);
  try {
    const bool json = args.Flag("--json");
    if (metric == "ate") return Ate(args, json);
    if (metric == "rpe") return Rpe(args, json);
    if (metric == "relations") return Relations(args, json);
    if (metric == "landmarks") return Landmarks(args, json);
    if (metric == "consistency") return Consistency(args, json);
    if (metric == "mount") return Mount(args, json);
    std::cerr << "ddslam eval: unknown metric '" << metric << "'\n";
    PrintGroupUsage(*FindVerb("eval"));
    return kExitConfig;
  } catch (const std::invalid_argument& e) {
    std::cerr << "ddslam eval " << metric << ": " << e.what() << "\n";
    return kExitConfig;
  } catch (const std::runtime_error& e) {
    std::cerr << "ddslam eval " << metric << ": " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace ddslam::cli
