// Fuzz target: configuration as users write it. The input is YAML text (a config layer); its lines
// "--set key=value" after a "====" line are command-line overrides. The layers are read by what every
// process reads (the dds section), by the two SLAM processes and by the simulator's world reader;
// each must either give a configuration or throw ConfigError / DatasetError naming the key. A world
// that loads and is small is also simulated.
#include <sstream>
#include <string>

#include "aruco_keys.hpp"
#include "bridge_keys.hpp"
#include "camera_keys.hpp"
#include "common/config.hpp"
#include "common/key_loader.hpp"
#include "datasets/records.hpp"
#include "datasets/simulator.hpp"
#include "fastslam_keys.hpp"
#include "fuzz_support.hpp"
#include "lidar_ingest_keys.hpp"
#include "map_server_keys.hpp"
#include "odometry_keys.hpp"
#include "replay/replay_config.hpp"
#include "runtime/component.hpp"
#include "tinyslam_keys.hpp"

namespace {

// Runs one reader; its ConfigError is the expected answer to a bad layer.
template <typename Reader>
void Read(Reader read) {
  try {
    read();
  } catch (const ddslam::ConfigError& e) {
    ddslam::fuzz::Rejected(e);
  } catch (const ddslam::datasets::DatasetError& e) {
    ddslam::fuzz::Rejected(e);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ddslam;
  const auto parts = fuzz::SplitParts(data, size, 2);
  ConfigTree tree;
  try {
    tree.LoadText(parts[0], "fuzz.yaml");
    std::istringstream overrides(parts[1]);
    for (std::string line; std::getline(overrides, line);) {
      if (line.rfind("--set ", 0) == 0) tree.Set(line.substr(6));
    }
  } catch (const ConfigError& e) {
    fuzz::Rejected(e);
    return 0;
  }
  Read([&] { (void)LoadTransportConfig(tree); });
  Read([&] { (void)tinyslam::LoadNodeConfig(tree); });
  Read([&] { (void)fastslam::LoadNodeConfig(tree); });
  Read([&] { (void)lidar_ingest::LoadNodeConfig(tree); });
  Read([&] { (void)odometry::LoadNodeConfig(tree); });
  Read([&] { (void)aruco::LoadNodeConfig(tree); });
  Read([&] { (void)camera::LoadNodeConfig(tree); });
  Read([&] { (void)map_server::LoadNodeConfig(tree); });
  Read([&] { (void)bridge::LoadNodeConfig(tree); });
  Read([&] { (void)LoadKeys(replay::ReplayKeys(), tree, "replay"); });
  Read([&] {
    const datasets::SimulationConfig world = datasets::LoadSimulationConfig(tree);
    const double scans = world.duration_s * world.scan_rate_hz;
    const double odometry = world.duration_s * world.odometry_rate_hz;
    if (scans <= 20 && odometry <= 200 && world.laser_beams <= 720 && !world.camera.enabled) {
      (void)datasets::Simulate(world);
    }
  });
  return 0;
}
