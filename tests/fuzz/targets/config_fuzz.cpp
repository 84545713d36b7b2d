// Fuzz target: configuration as users write it. The input is YAML text (a config layer); its lines
// "--set key=value" after a "====" line are command-line overrides. The layers are read by what every
// process reads (the dds section), by the two SLAM processes and by the simulator's world reader;
// each must either give a configuration or throw ConfigError / DatasetError naming the key. A world
// that loads and is small is also simulated.
#include <sstream>
#include <string>

#include "common/component.hpp"
#include "common/config.hpp"
#include "components/fastslam/node/node_config.hpp"
#include "components/tinyslam/node/node_config.hpp"
#include "datasets/records.hpp"
#include "datasets/simulator.hpp"
#include "fuzz_support.hpp"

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
