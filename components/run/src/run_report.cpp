// `ddslam run` results (see run_report.hpp).
#include "run/run_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "eval/published_results.hpp"
#include "eval/relations.hpp"
#include "eval/scan_consistency.hpp"
#include "eval/trajectory_metrics.hpp"
#include "grid/map_image.hpp"
#include "grid/series_plot.hpp"
#include "runtime/component.hpp"

namespace ddslam::run {
namespace {

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  return out + "\"";
}

// The saved map, or, for a backend without a grid, an empty (unknown) canvas around everything drawn.
grid::OccupancyMap Canvas(const RunRecord& r) {
  if (!r.map_yaml.empty()) return grid::LoadMap(r.map_yaml);
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the origin is always in the picture
  const auto extend = [&](double x, double y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  };
  for (const auto& p : r.trajectory) extend(p.pose.x_m, p.pose.y_m);
  for (const auto& [id, p] : r.landmarks) extend(p.x_m, p.y_m);
  grid::OccupancyMap map;
  map.resolution_m = 0.02;
  map.origin = {x0 - 1.0, y0 - 1.0, 0.0};
  map.width = static_cast<int>(std::ceil((x1 - x0 + 2.0) / map.resolution_m));
  map.height = static_cast<int>(std::ceil((y1 - y0 + 2.0) / map.resolution_m));
  map.data.assign(static_cast<size_t>(map.width) * static_cast<size_t>(map.height), -1);
  return map;
}

std::vector<double> SecondsToMilliseconds(const std::vector<double>& seconds) {
  std::vector<double> ms;
  ms.reserve(seconds.size());
  for (double s : seconds) ms.push_back(s * 1e3);
  return ms;
}

void WritePicture(const RunRecord& r, const std::string& path) {
  const grid::OccupancyMap map = Canvas(r);
  grid::PictureOverlays overlays;
  for (const auto& p : r.trajectory) overlays.trajectory.push_back({p.pose.x_m, p.pose.y_m});
  for (const auto& [id, p] : r.landmarks) overlays.landmarks.push_back(p);
  grid::WritePng(path, grid::RenderMapPicture(map, overlays));  // scaled to at least 800 pixels long
}

// A trajectory scored against the run's references: the relations, or the ground truth.
struct Scores {
  std::optional<eval::RelationsResult> relations;
  std::optional<eval::AteResult> ate;
  eval::EndErrorResult end;                            // against the ground truth
  eval::HeadingDriftResult heading;                    // likewise
  std::optional<eval::ConsistencyResult> consistency;  // no reference: how well the scans agree (Eq. 1)
};

Scores Score(const RunRecord& r, const eval::Trajectory& trajectory, const std::vector<eval::Relation>& reference) {
  Scores s;
  if (trajectory.size() < 2) return s;
  if (!reference.empty()) {
    s.relations = eval::EvaluateRelations(
        r.relations_mount ? eval::Mounted(trajectory, *r.relations_mount) : trajectory, reference);
  }
  if (!r.ground_truth.empty()) {
    s.ate = eval::EvaluateAte(trajectory, r.ground_truth);
    s.end = eval::EvaluateEndError(trajectory, r.ground_truth);
    s.heading = eval::EvaluateHeadingDrift(trajectory, r.ground_truth);
  }
  if (reference.empty() && r.ground_truth.empty() && !r.scans.empty()) {
    const Placement placed = PlaceScans(r.scans, trajectory);
    if (!placed.scans.empty()) s.consistency = eval::EvaluateScanConsistency(placed.scans, eval::ConsistencyOptions{});
  }
  return s;
}

// metrics.json's "dead_reckoning" entry (the same metrics on the dataset's odometry alone) or its
// "odometry" entry (on /odom as the odometry process published it).
std::string BaselineJson(const char* name, const Scores& b) {
  std::ostringstream json;
  json.precision(6);
  json << std::fixed << ",\n  \"" << name << "\": {";
  const char* comma = "";
  if (b.relations) {
    json << "\"relations_count\": " << b.relations->translation_m.count
         << ", \"relations_translation_m\": " << b.relations->translation_m.mean
         << ", \"relations_rotation_deg\": " << b.relations->rotation_deg.mean;
    comma = ", ";
  }
  if (b.ate) json << comma << "\"ate_rmse_m\": " << b.ate->rmse_m << ", \"ate_max_m\": " << b.ate->max_m;
  if (b.consistency) json << comma << "\"scan_consistency_m\": " << b.consistency->mean_m;
  if (b.end.valid) {
    json << ", \"end_error_m\": " << b.end.position_m << ", \"end_error_yaw_deg\": " << b.end.yaw_rad * 180 / M_PI;
  }
  if (b.heading.poses > 0) {
    json << ", \"heading_rms_deg\": " << b.heading.rms_rad * 180 / M_PI
         << ", \"heading_max_deg\": " << b.heading.max_rad * 180 / M_PI;
  }
  json << "}";
  return json.str();
}

// Everything scored of one run: the estimate and the dead reckoning against the references, the
// landmarks, the update times.
struct Evaluation {
  Scores scores, baseline, odometry;  // the estimate, the dataset's odometry, the odometry process's /odom
  eval::RpeResult rpe;                // the estimate only; read only with scores.ate
  std::optional<eval::KnownBenchmark> benchmark;
  std::optional<eval::LandmarkResult> landmarks;
  double p50_ms = 0, p95_ms = 0, p99_ms = 0, max_ms = 0;
  double speedup = 0;
};

// The landmarks by id, or, when the estimate names its landmarks itself (fastslam.association: ml;
// no two ids shared), paired by position after the trajectory's ATE alignment.
std::optional<eval::LandmarkResult> ScoreLandmarks(const RunRecord& r, const Scores& scores) {
  size_t shared = 0;
  for (const auto& [id, p] : r.landmarks) shared += r.landmark_truth.count(id);
  if (shared >= 2) return eval::EvaluateLandmarks(r.landmarks, r.landmark_truth);
  try {
    auto result = eval::EvaluateLandmarksByPosition(r.landmarks, r.landmark_truth,
                                                    scores.ate ? scores.ate->alignment : grid::Pose2{});
    result.by_position = true;
    return result;
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // nothing pairs: no landmark score (the report says none)
  }
}

Evaluation Evaluate(const RunRecord& r, const std::vector<eval::Relation>& reference) {
  Evaluation e;
  e.scores = Score(r, r.trajectory, reference);
  e.baseline = Score(r, r.dead_reckoning, reference);
  e.odometry = Score(r, r.odometry, reference);
  if (e.scores.ate) e.rpe = eval::EvaluateRpe(r.trajectory, r.ground_truth, 1.0);
  e.benchmark = eval::RecogniseBenchmark(reference);
  if (!r.landmark_truth.empty() && r.landmarks.size() >= 2) e.landmarks = ScoreLandmarks(r, e.scores);
  e.p50_ms = grid::Percentile(r.update_times_s, 0.5) * 1e3;
  e.p95_ms = grid::Percentile(r.update_times_s, 0.95) * 1e3;
  e.p99_ms = grid::Percentile(r.update_times_s, 0.99) * 1e3;
  e.max_ms = grid::Percentile(r.update_times_s, 1.0) * 1e3;
  e.speedup = r.wall_s > 0 ? r.data_span_s / r.wall_s : 0;
  return e;
}

// metrics.json's accuracy entries: relations, ATE and RPE, scan consistency.
void AccuracyJson(const Evaluation& e, std::ostringstream& json) {
  const auto& relations = e.scores.relations;
  const auto& ate = e.scores.ate;
  if (relations) {
    json << ",\n  \"relations\": {\"count\": " << relations->translation_m.count
         << ", \"translation_m\": " << relations->translation_m.mean
         << ", \"translation_std_m\": " << relations->translation_m.stddev
         << ", \"rotation_deg\": " << relations->rotation_deg.mean
         << ", \"exact_count\": " << relations->translation_exact_m.count
         << ", \"exact_translation_m\": " << relations->translation_exact_m.mean
         << ", \"exact_rotation_deg\": " << relations->rotation_exact_deg.mean << "}";
  }
  if (ate) {
    json << ",\n  \"ate\": {\"pairs\": " << ate->pairs << ", \"rmse_m\": " << ate->rmse_m
         << ", \"max_m\": " << ate->max_m << ", \"end_error_m\": " << e.scores.end.position_m
         << ", \"end_error_yaw_deg\": " << e.scores.end.yaw_rad * 180 / M_PI
         << "},\n  \"rpe\": {\"delta_m\": 1.0, \"pairs\": " << e.rpe.pairs
         << ", \"translation_m_per_m\": " << e.rpe.translation_m_per_m.mean
         << ", \"rotation_rad_per_m\": " << e.rpe.rotation_rad_per_m.mean << "}";
  }
  if (e.scores.consistency) {
    const eval::ConsistencyOptions options;
    json << ",\n  \"scan_consistency\": {\"scans\": " << e.scores.consistency->scans
         << ", \"returns\": " << e.scores.consistency->returns << ", \"near_m\": " << options.near_m
         << ", \"cap_m\": " << options.cap_m << ", \"mean_m\": " << e.scores.consistency->mean_m << "}";
  }
}

std::string MetricsJson(const RunRecord& r, const Evaluation& e) {
  std::ostringstream json;
  json.precision(6);
  json << std::fixed << "{\n  \"dataset\": " << JsonString(r.dataset) << ",\n  \"backend\": " << JsonString(r.backend)
       << ",\n  \"vendor\": " << JsonString(r.vendor) << ",\n  \"events\": {\"name\": " << JsonString(r.event_name)
       << ", \"in_dataset\": " << r.events_in_dataset << ", \"processed\": " << r.processed
       << ", \"skipped\": " << r.skipped << ", \"rejected\": " << r.rejected
       << ", \"dropped_by_front_ends\": " << r.dropped_upstream << "},\n  \"update_time_ms\": {\"p50\": " << e.p50_ms
       << ", \"p95\": " << e.p95_ms << ", \"p99\": " << e.p99_ms << ", \"max\": " << e.max_ms
       << "},\n  \"wall_s\": " << r.wall_s << ",\n  \"data_span_s\": " << r.data_span_s
       << ",\n  \"real_time_factor\": " << e.speedup;
  AccuracyJson(e, json);
  if (e.baseline.relations || e.baseline.ate || e.baseline.consistency)
    json << BaselineJson("dead_reckoning", e.baseline);
  if (e.odometry.relations || e.odometry.ate) json << BaselineJson("odometry", e.odometry);
  if (e.benchmark) {
    json << ",\n  \"published\": [";
    for (size_t i = 0; i < e.benchmark->results.size(); ++i) {
      const eval::PublishedResult& p = e.benchmark->results[i];
      json << (i ? ", " : "") << "{\"method\": " << JsonString(p.method) << ", \"source\": " << JsonString(p.source)
           << ", \"translation_m\": " << p.translation_m << "}";
    }
    json << "]";
  }
  if (e.landmarks) {
    json << ",\n  \"landmarks\": {\"paired_by\": \"" << (e.landmarks->by_position ? "position" : "id")
         << "\", \"matched\": " << e.landmarks->matched << ", \"only_estimate\": " << e.landmarks->only_estimate
         << ", \"only_reference\": " << e.landmarks->only_reference << ", \"rmse_m\": " << e.landmarks->rmse_m
         << ", \"sse_m2\": " << e.landmarks->sse_m2 << ", \"max_m\": " << e.landmarks->max_m << "}";
  }
  json << ",\n  \"parameters\": [";
  for (size_t i = 0; i < r.parameters.size(); ++i) json << (i ? ", " : "") << JsonString(r.parameters[i]);
  json << "]\n}\n";
  return json.str();
}

// The summary's relations lines: the estimate, the published results, the dead reckoning.
void RelationsSummary(const RunRecord& r, const Evaluation& e, std::ostringstream& summary) {
  const auto& relations = e.scores.relations;
  if (!relations) return;
  summary << "- relations error (Kuemmerle 2009, " << relations->translation_m.count << " relations): translation "
          << std::setprecision(4) << relations->translation_m.mean << std::setprecision(3) << " +- "
          << relations->translation_m.stddev << " m, rotation " << relations->rotation_deg.mean << " deg\n"
          << "- on the " << relations->translation_exact_m.count << " relations between scan stamps: translation "
          << relations->translation_exact_m.mean << " m, rotation " << relations->rotation_exact_deg.mean << " deg\n";
  if (r.relations_mount) {
    summary << "  (of the laser's poses: the trajectory composed with the laser mount given, ["
            << r.relations_mount->x_m << ", " << r.relations_mount->y_m << ", " << r.relations_mount->yaw_rad << "])\n";
  }
  if (e.benchmark) {
    summary << "  published on " << e.benchmark->name << ", over all relations:\n";
    for (const eval::PublishedResult& p : e.benchmark->results) summary << "  - " << eval::Describe(p) << "\n";
  }
  if (e.baseline.relations) {
    summary << "- dead reckoning (the dataset's odometry alone), the same relations: translation "
            << e.baseline.relations->translation_m.mean << " m, rotation " << e.baseline.relations->rotation_deg.mean
            << " deg\n";
  }
}

// The summary's ground-truth lines: ATE, RPE and end error, and the dead reckoning's.
void GroundTruthSummary(const Evaluation& e, std::ostringstream& summary) {
  const auto& ate = e.scores.ate;
  if (!ate) return;
  summary << "- ATE against the ground truth (SE(2)-aligned, " << ate->pairs << " poses): rmse " << ate->rmse_m
          << " m, max " << ate->max_m << " m; RPE over 1 m: " << e.rpe.translation_m_per_m.mean << " m/m, "
          << e.rpe.rotation_rad_per_m.mean << " rad/m\n";
  if (e.scores.end.valid) {
    summary << "- end error (anchored at the first pose): " << e.scores.end.position_m << " m, "
            << e.scores.end.yaw_rad * 180 / M_PI << " deg\n";
  }
  for (const auto& [name, s] : {std::pair{"dead reckoning (the dataset's odometry alone)", &e.baseline},
                                std::pair{"/odom (the odometry process's output)", &e.odometry}}) {
    if (!s->ate) continue;
    summary << "- " << name << ": ATE rmse " << s->ate->rmse_m << " m, max " << s->ate->max_m << " m; end error "
            << s->end.position_m << " m, " << s->end.yaw_rad * 180 / M_PI << " deg; heading rms "
            << s->heading.rms_rad * 180 / M_PI << " deg, max " << s->heading.max_rad * 180 / M_PI << " deg\n";
  }
}

std::string Summary(const RunRecord& r, const Evaluation& e) {
  std::ostringstream summary;
  summary.precision(3);
  summary << std::fixed << "- " << r.event_name << ": " << r.processed << " processed of " << r.events_in_dataset
          << " (" << r.skipped << " skipped, " << r.rejected << " rejected"
          << (r.dropped_upstream > 0 ? ", " + std::to_string(r.dropped_upstream) + " dropped by the front ends" : "")
          << ")\n"
          << "- per-message update time: median " << e.p50_ms << " ms, p95 " << e.p95_ms << " ms, p99 " << e.p99_ms
          << " ms, max " << e.max_ms << " ms\n"
          << "- wall time " << r.wall_s << " s for " << r.data_span_s << " s of data: x" << e.speedup << " real time\n";
  RelationsSummary(r, e, summary);
  GroundTruthSummary(e, summary);
  if (e.landmarks) {
    summary << "- landmarks: " << e.landmarks->matched
            << (e.landmarks->by_position ? " paired by position" : " matched") << " (" << e.landmarks->only_estimate
            << " only estimated, " << e.landmarks->only_reference << " only in the truth), RMSE " << e.landmarks->rmse_m
            << " m after Kabsch alignment (SSE " << e.landmarks->sse_m2 << " m^2)\n";
  }
  if (e.scores.consistency) {
    summary << "- no reference next to the dataset; scan consistency (each return's distance to the nearest "
               "return of the scans within 3 m, capped at 0.3 m; lower is better): "
            << std::setprecision(4) << e.scores.consistency->mean_m << " m";
    if (e.baseline.consistency) {
      summary << "; dead reckoning (the dataset's odometry alone) " << e.baseline.consistency->mean_m << " m";
    }
    summary << std::setprecision(3) << "\n";
  } else if (!e.scores.relations && !e.scores.ate) {
    summary << "- accuracy: the dataset has no reference next to it\n";
  }
  return summary.str();
}

std::string Report(const RunRecord& r, const std::string& summary) {
  std::ostringstream report;
  report << "# ddslam run\n\n- dataset: `" << r.dataset << "`\n- backend: " << r.backend << " on " << r.vendor << "\n"
         << summary << "\n## Map\n\n![the map, the trajectory in red"
         << (r.landmarks.empty() ? "" : ", landmarks in blue") << "](map.png)\n\n"
         << "## Update time per message\n\n![the backend's update time per message (" << r.event_name
         << "), in order, ms: per pixel column the median (dark) and the maximum (light)](update_time.png)\n\n"
         << "## Files\n\n"
         << (r.map_yaml.empty() ? "" : "`map.yaml` + `map.pgm` (nav2 map, saved by map_server), ") << "`map.png` ("
         << (r.map_yaml.empty() ? "" : "map, ") << "trajectory in red"
         << (r.landmarks.empty() ? "" : ", landmarks in blue") << "), `update_time.png`, `trajectory.tum`, "
         << (r.ground_truth.empty() ? "" : "`ground_truth.tum` (the simulator's true poses), ")
         << (r.landmarks.empty() ? "" : "`landmarks.csv`, ")
         << (r.landmark_truth.empty() ? "" : "`landmarks_truth.csv` (the dataset's true landmarks), ")
         << "`metrics.json`, `processes.log`.\n\n## Parameters\n\n";
  for (const auto& p : r.parameters) report << "- `" << p << "`\n";
  return report.str();
}

}  // namespace

int WriteRunResults(const RunRecord& r, const std::string& relations_path, const std::string& out_dir) {
  try {
    eval::WriteTum(out_dir + "/trajectory.tum", r.trajectory);
    if (!r.ground_truth.empty()) eval::WriteTum(out_dir + "/ground_truth.tum", r.ground_truth);
    if (!r.landmarks.empty()) eval::WriteLandmarksCsv(out_dir + "/landmarks.csv", r.landmarks);
    if (!r.landmark_truth.empty()) eval::WriteLandmarksCsv(out_dir + "/landmarks_truth.csv", r.landmark_truth);
    WritePicture(r, out_dir + "/map.png");
    grid::WritePng(out_dir + "/update_time.png", grid::RenderSeriesPlot(SecondsToMilliseconds(r.update_times_s)));
    const std::vector<eval::Relation> reference =
        relations_path.empty() ? std::vector<eval::Relation>{} : eval::ReadRelations(relations_path);
    const Evaluation e = Evaluate(r, reference);
    std::ofstream(out_dir + "/metrics.json") << MetricsJson(r, e);
    const std::string summary = Summary(r, e);
    std::ofstream(out_dir + "/report.md") << Report(r, summary);
    std::cout << summary << "results in " << out_dir << " (report.md, map.png, metrics.json)\n";
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "ddslam run: writing the results failed: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace ddslam::run
