// Every process's declared keys (see declared_keys.hpp).
#include "declared_keys.hpp"

#include "aruco_keys.hpp"
#include "bridge_keys.hpp"
#include "camera_keys.hpp"
#include "common/component.hpp"
#include "fastslam_keys.hpp"
#include "lidar_ingest_keys.hpp"
#include "map_server_keys.hpp"
#include "odometry_keys.hpp"
#include "replay/replay_config.hpp"
#include "tinyslam_keys.hpp"

namespace ddslam::cli {
namespace {

keys::ComponentKeys DdsKeys() {
  keys::ComponentKeys dds{"dds", "every process: the DDS vendor, domain, discovery, QoS and security",
                          TransportKeys().Describe(), TransportKeys().FirstValueViolation({})};
  for (keys::KeyInfo& key : dds.keys) {
    if (key.name == "security.enclave") key.default_value = "\"/ddslam/<executable>\"";
  }
  return dds;
}

}  // namespace

std::vector<keys::ComponentKeys> AllDeclaredKeys() {
  return {DdsKeys(),
          replay::DeclaredKeys(),
          lidar_ingest::DeclaredKeys(),
          odometry::DeclaredKeys(),
          tinyslam::DeclaredKeys(),
          fastslam::DeclaredKeys(),
          camera::DeclaredKeys(),
          aruco::DeclaredKeys(),
          map_server::DeclaredKeys(),
          bridge::DeclaredKeys()};
}

}  // namespace ddslam::cli
