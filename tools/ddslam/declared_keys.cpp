// Every process's declared keys (see declared_keys.hpp).
#include "declared_keys.hpp"

#include "bridge_keys.hpp"
#include "fastslam_keys.hpp"
#include "lidar_ingest_keys.hpp"
#include "map_merge_keys.hpp"
#include "map_server_keys.hpp"
#include "odometry_keys.hpp"
#include "replay/replay_config.hpp"
#include "runtime/component.hpp"
#include "tinyslam_keys.hpp"
#if DDSLAM_WITH_CAMERA
#include "aruco_keys.hpp"
#include "camera_keys.hpp"
#endif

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
  std::vector<keys::ComponentKeys> all{
      DdsKeys(),
      replay::DeclaredKeys(),
      keys::Declare("lidar_ingest", "Laser scans in (a topic, an LDS-01 or a Hokuyo URG), filtered and retimed out",
                    lidar_ingest::NodeKeys()),
      keys::Declare("odometry", "Odometry: pose passthrough, twist integration or differential-drive wheel ticks",
                    odometry::NodeKeys()),
      keys::Declare("tinyslam", "tinySLAM: single-hypothesis grid SLAM with loop closure", tinyslam::NodeKeys()),
      keys::Declare("fastslam",
                    "FastSLAM 1.0 or 2.0, known or maximum-likelihood correspondences, one EKF per landmark",
                    fastslam::NodeKeys())};
#if DDSLAM_WITH_CAMERA  // a build without the camera parts has neither process (CMakeLists.txt)
  all.push_back(keys::Declare("camera", "Camera driver: a V4L2 device, a video file or an image folder to image topics",
                              camera::NodeKeys()));
  all.push_back(
      keys::Declare("aruco", "ArUco marker detection: images in, range/bearing sightings out", aruco::NodeKeys()));
#endif
  all.push_back(keys::Declare("map_server", "Map server: the latest map latched, saved as nav2 map.yaml + PGM",
                              map_server::NodeKeys()));
  all.push_back(keys::Declare("map_merge",
                              "Map merge: several robots' landmark maps aligned by the landmarks they share and fused",
                              map_merge::NodeKeys()));
  all.push_back(
      keys::Declare("bridge", "Foxglove WebSocket bridge and web view of the DDS topics", bridge::NodeKeys()));
  return all;
}

}  // namespace ddslam::cli
