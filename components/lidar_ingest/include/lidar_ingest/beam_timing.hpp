#pragma once
// A driver's beam timing, where its message says it wrong, rewritten into the ROS LaserScan
// convention that deskew relies on: the stamp is the first beam's time, the beams run in the order
// they were measured, and beam i was measured at stamp + i * time_increment. The TurtleBot3 LDS-01's
// ROS 2 driver (hls_lfcd_lds_driver) breaks all three: it stamps a scan after reading the whole
// turn, fills its array backwards (ranges[359 - k] holds the k-th beam measured) and declares a
// time_increment unrelated to the 0.2 s turn (2.99e-5 s, scan_time 0, in the versions that
// compute it from the raw motor speed / 1e8).
#include "grid/laser_scan.hpp"

namespace ddslam::lidar_ingest {

// Whose timing the scans have: as the three keys below say (kDeclared: all off, the message's), the
// LDS-01's ROS 2 driver, or that driver when a scan is declared as it declares them.
enum class BeamTimingDriver { kDeclared, kLds01Ros2, kAuto };

// How the driver really times its beams (config: lidar_ingest.beam_timing).
struct BeamTimingConfig {
  double sweep_s = 0.0;                // > 0: the time from the first beam to the last, whatever time_increment says
  bool reverse_chronological = false;  // the array runs backwards in time: its last beam was measured first
  bool stamped_at_last_beam = false;   // the stamp is the time of the last beam measured, not of the first
  BeamTimingDriver driver = BeamTimingDriver::kDeclared;  // kLds01Ros2 / kAuto: the three above are not set

  bool Rewrites() const { return sweep_s > 0 || reverse_chronological || stamped_at_last_beam; }
};

// The LDS-01's ROS 2 driver: one turn in 0.2 s (300 rpm), so 359 / 360 of it from the first beam to
// the last; stamped after the turn is read; ranges[359 - k] holds the k-th beam measured.
BeamTimingConfig Lds01Ros2DriverTiming();

// Whether a scan is declared as that driver declares its scans: 360 beams from angle 0 in steps of
// one degree, range_max 3.5 m, scan_time 0 and a time_increment under 0.1 ms (2.99e-5 s: the raw
// motor speed / 1e8), which no turn of 360 beams at a scan rate under 25 Hz can have.
bool DeclaredAsTheLds01Ros2Driver(const grid::LaserScan& scan, double scan_time_s);

// The timing to apply to `scan` (declared with `scan_time_s`) under `config`.
BeamTimingConfig EffectiveTiming(const BeamTimingConfig& config, const grid::LaserScan& scan, double scan_time_s);

// The scan in the ROS convention: with `reverse_chronological` the arrays are reversed and the angles
// kept (angle_min moves to the old last beam's, angle_increment changes sign); time_increment becomes
// sweep_s / (n - 1) (or |the declared one|); with `stamped_at_last_beam` the stamp moves back by the
// sweep. Unchanged when the configuration rewrites nothing.
grid::LaserScan RetimeScan(const grid::LaserScan& scan, const BeamTimingConfig& config);

}  // namespace ddslam::lidar_ingest
