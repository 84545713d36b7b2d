#pragma once
// The tinySLAM parameters' declarations (name, type, range, unit, doc; the defaults are the structs'):
// what the process reads from its `tinyslam:` section and what TinySlamConfig::Validate checks.
#include "keys/key_set.hpp"
#include "tinyslam/config.hpp"
#include "tinyslam/scan_pairing.hpp"

namespace ddslam::tinyslam {

const keys::KeySet<MotionConfig>& MotionKeys();
const keys::KeySet<MapConfig>& MapKeys();
const keys::KeySet<MatcherConfig>& MatcherKeys();
const keys::KeySet<OdometryFusionConfig>& OdometryFusionKeys();
const keys::KeySet<LoopClosureConfig>& LoopClosureKeys();
const keys::KeySet<LocalizationConfig>& LocalizationKeys();
// motion., map., matcher., odometry_fusion., loop_closure., localization.
const keys::KeySet<TinySlamConfig>& TinySlamKeys();
// How scans are paired with odometry (at the section's top level).
const keys::KeySet<ScanPairingConfig>& ScanPairingKeys();

}  // namespace ddslam::tinyslam
