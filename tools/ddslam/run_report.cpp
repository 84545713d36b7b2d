// `ddslam run` results (see run_report.hpp).
#include "run_report.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "eval/relations.hpp"
#include "grid/map_image.hpp"

namespace ddslam::cli {
namespace {

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[static_cast<size_t>(q * static_cast<double>(values.size() - 1) + 0.5)];
}

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  return out + "\"";
}

}  // namespace

int WriteRunResults(const RunRecord& r, const std::string& relations_path, const std::string& out_dir) {
  try {
    const std::string tum = out_dir + "/trajectory.tum";
    eval::WriteTum(tum, r.trajectory);
    const grid::OccupancyMap map = grid::LoadMap(r.map_yaml);
    const int scale = map.width * map.height < 1000000 ? 2 : 1;
    grid::RgbImage image = grid::RenderMap(map, scale);
    std::vector<grid::Point2> path;
    for (const auto& p : r.trajectory) path.push_back({p.pose.x_m, p.pose.y_m});
    grid::DrawPath(image, map, scale, path, {220, 30, 30});
    grid::WritePng(out_dir + "/map.png", image);

    std::optional<eval::RelationsResult> relations;
    if (!relations_path.empty() && r.trajectory.size() >= 2) {
      relations = eval::EvaluateRelations(r.trajectory, eval::ReadRelations(relations_path));
    }
    const double p50 = Percentile(r.update_times_s, 0.5) * 1e3, p95 = Percentile(r.update_times_s, 0.95) * 1e3,
                 p99 = Percentile(r.update_times_s, 0.99) * 1e3, max = Percentile(r.update_times_s, 1.0) * 1e3;
    const double speedup = r.wall_s > 0 ? r.data_span_s / r.wall_s : 0;

    std::ostringstream json;
    json.precision(6);
    json << std::fixed << "{\n  \"dataset\": " << JsonString(r.dataset) << ",\n  \"backend\": " << JsonString(r.backend)
         << ",\n  \"vendor\": " << JsonString(r.vendor) << ",\n  \"scans\": {\"in_dataset\": " << r.scans_in_dataset
         << ", \"processed\": " << r.processed << ", \"skipped\": " << r.skipped << ", \"rejected\": " << r.rejected
         << "},\n  \"update_time_ms\": {\"p50\": " << p50 << ", \"p95\": " << p95 << ", \"p99\": " << p99
         << ", \"max\": " << max << "},\n  \"wall_s\": " << r.wall_s << ",\n  \"data_span_s\": " << r.data_span_s
         << ",\n  \"real_time_factor\": " << speedup;
    if (relations) {
      json << ",\n  \"relations\": {\"count\": " << relations->translation_m.count
           << ", \"translation_m\": " << relations->translation_m.mean
           << ", \"translation_std_m\": " << relations->translation_m.stddev
           << ", \"rotation_deg\": " << relations->rotation_deg.mean
           << ", \"exact_count\": " << relations->translation_exact_m.count
           << ", \"exact_translation_m\": " << relations->translation_exact_m.mean
           << ", \"exact_rotation_deg\": " << relations->rotation_exact_deg.mean << "}";
    }
    json << ",\n  \"parameters\": [";
    for (size_t i = 0; i < r.parameters.size(); ++i) json << (i ? ", " : "") << JsonString(r.parameters[i]);
    json << "]\n}\n";
    std::ofstream(out_dir + "/metrics.json") << json.str();

    std::ostringstream summary;
    summary.precision(3);
    summary << std::fixed << "- scans: " << r.processed << " processed of " << r.scans_in_dataset << " (" << r.skipped
            << " skipped, " << r.rejected << " rejected)\n"
            << "- per-scan update time: median " << p50 << " ms, p95 " << p95 << " ms, p99 " << p99 << " ms, max "
            << max << " ms\n"
            << "- wall time " << r.wall_s << " s for " << r.data_span_s << " s of data: x" << speedup << " real time\n";
    if (relations) {
      summary << "- relations error (Kuemmerle 2009, " << relations->translation_m.count << " relations): translation "
              << relations->translation_m.mean << " +- " << relations->translation_m.stddev << " m, rotation "
              << relations->rotation_deg.mean << " deg\n"
              << "- on the " << relations->translation_exact_m.count << " relations between scan stamps: translation "
              << relations->translation_exact_m.mean << " m, rotation " << relations->rotation_exact_deg.mean
              << " deg\n";
    } else {
      summary << "- accuracy: the dataset has no reference next to it\n";
    }
    std::ostringstream report;
    report << "# ddslam run\n\n- dataset: `" << r.dataset << "`\n- backend: " << r.backend << " on " << r.vendor << "\n"
           << summary.str() << "\n## Files\n\n"
           << "`map.yaml` + `map.pgm` (nav2 map, saved by map_server), `map.png` (map with the trajectory in red), "
              "`trajectory.tum`, `metrics.json`, `processes.log`.\n\n## Parameters\n\n";
    for (const auto& p : r.parameters) report << "- `" << p << "`\n";
    std::ofstream(out_dir + "/report.md") << report.str();
    std::cout << summary.str() << "results in " << out_dir << " (report.md, map.png, metrics.json)\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "ddslam run: writing the results failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace ddslam::cli
