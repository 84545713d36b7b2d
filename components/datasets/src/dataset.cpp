// Format detection and dispatch (see dataset.hpp).
#include "datasets/dataset.hpp"

#include <cmath>
#include <memory>

#include "common/config.hpp"
#include "datasets/carmen.hpp"
#include "datasets/mrclam.hpp"
#include "datasets/simulator.hpp"
#include "datasets/stamp_order.hpp"
#include "datasets/synthetic_clock.hpp"

namespace ddslam::datasets {

Format ParseFormat(const std::string& name) {
  if (name == "carmen") return Format::kCarmen;
  if (name == "coreslam") return Format::kCoreslam;
  if (name == "mrclam") return Format::kMrclam;
  if (name == "simulation") return Format::kSimulation;
  throw DatasetError("format " + name + ": expected carmen, coreslam, mrclam or simulation");
}

const char* FormatName(Format format) {
  switch (format) {
    case Format::kCarmen: return "carmen";
    case Format::kCoreslam: return "coreslam";
    case Format::kMrclam: return "mrclam";
    case Format::kSimulation: return "simulation";
  }
  return "?";
}

const char* OdometryKindName(OdometryKind kind) {
  switch (kind) {
    case OdometryKind::kPose: return "pose";
    case OdometryKind::kVelocity: return "velocity";
    case OdometryKind::kWheelTicks: return "wheel_ticks";
  }
  return "?";
}

namespace {

void AddNote(Dataset& d, const std::string& note) { d.notes += (d.notes.empty() ? "" : "; ") + note; }

}  // namespace

Format DetectFormat(const std::string& path) {
  if (IsMrclamDirectory(path)) return Format::kMrclam;
  if (IsSimulationWorld(path)) return Format::kSimulation;
  if (IsCoreslamLog(path)) return Format::kCoreslam;
  return Format::kCarmen;
}

Dataset ReadDataset(const std::string& path, Format format, const DatasetOptions& o) {
  Dataset out;
  out.format = format;
  if (format != Format::kMrclam && format != Format::kSimulation && o.robot != 1) {
    throw DatasetError(path + ": robot " + std::to_string(o.robot) + ": a " + FormatName(format) +
                       " log has one robot");
  }
  if (o.laser_mount && format != Format::kCarmen && format != Format::kCoreslam) {
    throw DatasetError(
        path + ": a laser mount can be given only to a CARMEN or CoreSLAM log (" + std::string(FormatName(format)) +
        (format == Format::kSimulation ? ": the world gives its own, laser.mount)" : ": it has no laser)"));
  }
  if (o.laser_mount && !(std::isfinite(o.laser_mount->x_m) && std::isfinite(o.laser_mount->y_m) &&
                         std::isfinite(o.laser_mount->yaw_rad))) {
    throw DatasetError(path + ": the laser mount must be finite");
  }
  if (format == Format::kMrclam) {
    MrclamOptions options;
    options.robot = o.robot;
    options.skip_bad_lines = o.skip_bad_lines;
    MrclamLog log = ReadMrclam(path, options);
    out.records = std::move(log.records);
    out.ground_truth = std::move(log.ground_truth);
    out.landmarks = std::move(log.landmarks);
    out.odometry = OdometryKind::kVelocity;
    out.skipped_lines = log.skipped_lines;
    out.skipped_reasons = std::move(log.skipped_reasons);
    if (log.repeated_odometry_stamps > 0) {
      const bool one = log.repeated_odometry_stamps == 1;
      AddNote(out, "merged " + std::to_string(log.repeated_odometry_stamps) +
                       (one ? " odometry line" : " odometry lines") +
                       " repeating the previous line's stamp into it (the later velocities held)");
    }
    if (log.robot_sightings > 0) {
      AddNote(out, "robot " + std::to_string(o.robot) + ": " + std::to_string(log.robot_sightings) +
                       " sightings of other robots, sent on robot_sightings");
    }
    if (log.unknown_barcodes > 0) {
      AddNote(out, "robot " + std::to_string(o.robot) + ": dropped " + std::to_string(log.unknown_barcodes) +
                       " sightings of unknown barcodes");
    }
  } else if (format == Format::kSimulation) {
    SimulationConfig config;
    try {
      ConfigTree tree;
      LoadWorldFile(tree, path);
      SelectSimulatedRobot(tree, o.robot);
      config = LoadSimulationConfig(tree);
      tree.RejectUnknown();
    } catch (const ConfigError& e) {
      throw DatasetError(e.what());
    }
    SimulationOutput sim = Simulate(config);
    out.records = std::move(sim.records);
    out.ground_truth = std::move(sim.ground_truth);
    out.landmarks = std::move(sim.landmarks);
    out.laser_mount = config.laser_mount;
    out.simulation = std::make_shared<const SimulationConfig>(std::move(config));
  } else if (format == Format::kCoreslam) {
    CoreslamOptions options = o.coreslam;
    options.skip_bad_lines = o.skip_bad_lines;
    CoreslamLog log = ReadCoreslam(path, options);
    out.odometry = OdometryKind::kWheelTicks;
    out.laser_mount = options.laser_mount;
    out.records = std::move(log.records);
    out.skipped_lines = log.skipped_lines;
    out.skipped_reasons = std::move(log.skipped_reasons);
  } else {
    CarmenOptions options;
    options.skip_bad_lines = o.skip_bad_lines;
    CarmenLog log = ReadCarmen(path, options);
    out.records = std::move(log.records);
    out.skipped_lines = log.skipped_lines;
    out.skipped_reasons = std::move(log.skipped_reasons);
    if (log.unstamped_odometry > 0) {
      AddNote(out, "ignored " + std::to_string(log.unstamped_odometry) +
                       " ODOM lines with zero stamps (corrected poses; each scan line carries its odometry)");
    }
  }
  if (o.laser_mount) {
    out.laser_mount = *o.laser_mount;
    AddNote(out, "the laser mount given: [" + std::to_string(out.laser_mount.x_m) + ", " +
                     std::to_string(out.laser_mount.y_m) + ", " + std::to_string(out.laser_mount.yaw_rad) + "]");
  }
  for (Record& record : out.records) {
    if (auto* scan = std::get_if<LaserRecord>(&record)) scan->mount = out.laser_mount;
  }
  if (format == Format::kCarmen || format == Format::kCoreslam) {
    if (const auto why = DegenerateStamps(out.records)) {
      if (!(o.synthetic_scan_period_s > 0)) throw DatasetError(path + ": the synthetic scan period must be > 0");
      ApplySyntheticClock(out.records, o.synthetic_scan_period_s);
      out.synthetic_clock = true;
      AddNote(out, "the log's stamps cannot be replayed (" + *why + "): using a synthetic clock, scan k at (k + 1) * " +
                       std::to_string(o.synthetic_scan_period_s) + " s");
    } else if (!o.keep_file_order) {
      // Data at rest: records whose stamps step back are put in stamp order once, here.
      out.stamp_order = SortByStamp(out.records);
      if (out.stamp_order.moved() > 0) AddNote(out, DescribeStampOrder(out.stamp_order));
    }
  }
  if (out.skipped_lines > 0) {
    AddNote(out, "skipped " + std::to_string(out.skipped_lines) + " malformed line" +
                     (out.skipped_lines == 1 ? "" : "s") + " (--skip-bad-lines)");
  }
  return out;
}

}  // namespace ddslam::datasets
