// `ddslam launch` with real processes: a SIGKILLed child is respawned and the pipeline keeps
// producing poses; SIGINT stops everything within 5 s with no process left behind; a required
// process that fails to start fails the launch with its name; a bad graph starts nothing.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>

#include "child_process.hpp"
#include "driver_messages.hpp"
#include "nav_msgs.h"
#include "runtime/msg_conversions.hpp"
#include "sensor_msgs.h"
#include "synthetic_world.hpp"
#include "transport/node.hpp"

namespace ddslam::testing {
namespace {

using namespace std::chrono;
using transport::QosProfile;

std::string WriteGraph(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "ddslam_launch_" + name + "_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

// The pid in a "[name] started (pid N)" line.
pid_t PidIn(const std::string& line) {
  const size_t at = line.find("(pid ");
  return at == std::string::npos ? -1 : static_cast<pid_t>(std::stol(line.substr(at + 5)));
}

bool Alive(pid_t pid) { return kill(pid, 0) == 0 || errno != ESRCH; }

// Plays a robot standing in the synthetic room: a scan and an odometry message per call.
class Drivers {
 public:
  explicit Drivers(transport::Node& node)
      : scans_(node.CreatePublisher<sensor_msgs::msg::dds_::LaserScan_>("/scan", QosProfile::kSensor)),
        odom_(node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>("/odom", QosProfile::kSensor)),
        scan_(tinyslam::testing::Room().ScanFrom({3.0, 2.5, 0.3}, 360, 2 * M_PI * 359 / 360, 12.0)) {}

  void Tick() {
    stamp_s_ += 0.1;
    odom_->Publish(OdometryMessage({3.0, 2.5, 0.3}, stamp_s_));
    scans_->Publish(ScanMessage(scan_, stamp_s_));
  }

 private:
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::LaserScan_>> scans_;
  std::unique_ptr<transport::Publisher<nav_msgs::msg::dds_::Odometry_>> odom_;
  tinyslam::Scan scan_;
  double stamp_s_ = 100.0;
};

TEST(Launch, RespawnsAKilledProcessAndStopsEverythingOnSigint) {
  const std::string graph = WriteGraph("respawn",
                                       "name: respawn-test\n"
                                       "env:\n  DDSLAM_DOMAIN_ID: \"194\"\n"
                                       "processes:\n"
                                       "  - name: slam\n    executable: tinyslam\n    config: [config/tinyslam.yaml]\n"
                                       "    set: {tinyslam.map.initial_size_m: 12}\n"
                                       "    respawn: true\n    respawn_backoff_s: 0.1\n"
                                       "  - name: map_server\n    executable: map_server\n    requires: [slam]\n");
  ChildProcess launch({BinPath("ddslam"), "launch", graph});
  const pid_t first = PidIn(launch.WaitForLine("[slam] started (pid", seconds(20)));
  const pid_t server = PidIn(launch.WaitForLine("[map_server] started (pid", seconds(20)));
  ASSERT_GT(first, 0) << launch.output();
  ASSERT_GT(server, 0) << launch.output();

  transport::Node node({transport::Vendor::kCycloneDds, 194, transport::Discovery::kLocalhost});
  Drivers drivers(node);
  size_t poses = 0;
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>("/pose", QosProfile::kState,
                                                                       [&](const auto&, const auto&) { ++poses; });
  // Drive at 10 Hz until poses come back.
  const auto drive_until_poses = [&](size_t more) {
    const size_t target = poses + more;
    for (int tick = 0; tick < 300 && poses < target; ++tick) {
      drivers.Tick();
      node.SpinUntil([&] { return poses >= target; }, milliseconds(100));
    }
    return poses >= target;
  };
  ASSERT_TRUE(drive_until_poses(3)) << launch.output();

  kill(first, SIGKILL);
  EXPECT_NE(launch.WaitForLine("[slam] exited with code 137; respawn 1 of 3", seconds(20)), "") << launch.output();
  const pid_t second = PidIn(launch.WaitForLine("[slam] started (pid", seconds(20)));
  ASSERT_GT(second, 0) << launch.output();
  EXPECT_NE(second, first);
  EXPECT_TRUE(drive_until_poses(3)) << "no poses after the respawn\n" << launch.output();

  launch.Signal(SIGINT);
  EXPECT_EQ(launch.WaitForExit(seconds(60)), 0) << launch.output();
  // Every process ended on its SIGINT: none needed the SIGTERM or SIGKILL escalation.
  EXPECT_EQ(launch.output().find("after SIGINT: SIGTERM"), std::string::npos) << launch.output();
  EXPECT_EQ(launch.output().find("SIGKILL"), std::string::npos) << launch.output();
  EXPECT_FALSE(Alive(second)) << "slam left running";
  EXPECT_FALSE(Alive(server)) << "map_server left running";
  // Reverse start order: map_server (started last) is stopped first (the supervisor says so as it
  // stops each; the processes' own lines may interleave).
  const size_t map_server_stopped = launch.output().find("[map_server] stopping (SIGINT)");
  ASSERT_NE(map_server_stopped, std::string::npos) << launch.output();
  EXPECT_LT(map_server_stopped, launch.output().find("[slam] stopping (SIGINT)")) << launch.output();
  std::remove(graph.c_str());
}

TEST(Launch, AProcessThatRefusesItsConfigurationStartsNothing) {
  const std::string graph = WriteGraph("refused",
                                       "env:\n  DDSLAM_DOMAIN_ID: \"195\"\n"
                                       "processes:\n"
                                       "  - name: map_server\n    executable: map_server\n"
                                       "  - name: slam\n    executable: tinyslam\n"
                                       "    set: {tinyslam.map.resolution_m: 5}\n");
  ChildProcess launch({BinPath("ddslam"), "launch", graph});
  EXPECT_EQ(launch.WaitForExit(seconds(20)), 2) << launch.output();
  // The process's own message, naming the key and the allowed range, and nothing started.
  EXPECT_NE(launch.output().find("ddslam launch: slam: tinyslam: configuration error:"), std::string::npos)
      << launch.output();
  EXPECT_NE(launch.output().find("tinyslam.map.resolution_m: must be in [0.01, 1], got 5"), std::string::npos)
      << launch.output();
  EXPECT_NE(launch.output().find("nothing was started"), std::string::npos) << launch.output();
  EXPECT_EQ(launch.output().find("started (pid"), std::string::npos) << launch.output();
  std::remove(graph.c_str());
}

TEST(Launch, ARequiredProcessThatFailsToStartFailsTheLaunch) {
  // A configuration that passes the check but cannot run: the map file to start from is missing.
  const std::string graph = WriteGraph("required",
                                       "env:\n  DDSLAM_DOMAIN_ID: \"195\"\n"
                                       "processes:\n"
                                       "  - name: slam\n    executable: tinyslam\n"
                                       "  - name: server\n    executable: map_server\n"
                                       "    set: {map_server.load_map_yaml: /nonexistent/map.yaml}\n");
  ChildProcess launch({BinPath("ddslam"), "launch", graph});
  EXPECT_EQ(launch.WaitForExit(seconds(20)), 3) << launch.output();
  EXPECT_NE(launch.output().find("required process 'server' exited with code 3"), std::string::npos) << launch.output();
  EXPECT_NE(launch.output().find("map_server.load_map_yaml: /nonexistent/map.yaml"), std::string::npos)
      << launch.output();
  const pid_t slam = PidIn(launch.output().substr(launch.output().find("[slam] started")));
  EXPECT_FALSE(Alive(slam));
  std::remove(graph.c_str());
}

TEST(Launch, ABadGraphStartsNothing) {
  const std::string graph = WriteGraph("bad",
                                       "processes:\n"
                                       "  - name: map_server\n    executable: map_server\n"
                                       "  - name: slam\n    executable: tinyslam-that-is-not-built\n");
  ChildProcess launch({BinPath("ddslam"), "launch", graph});
  EXPECT_EQ(launch.WaitForExit(seconds(20)), 2) << launch.output();
  EXPECT_NE(launch.output().find(graph + ":5: processes.slam.executable: 'tinyslam-that-is-not-built'"),
            std::string::npos)
      << launch.output();
  EXPECT_EQ(launch.output().find("started"), std::string::npos) << launch.output();
  std::remove(graph.c_str());
}

}  // namespace
}  // namespace ddslam::testing
