// The bridge during a live replay of the simulated room (bringup/replay.yaml at twice real time), on
// each vendor: an independent Foxglove client (@foxglove/ws-protocol + @foxglove/cdr, run by node)
// subscribes to /map and /pose and decodes them while another client stalls without reading; and the
// built-in page, opened in headless Chromium, draws the map, scan, pose and trail (checked in the
// screenshot's pixels).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <opencv2/imgcodecs.hpp>

#include "child_process.hpp"

namespace ddslam::testing {
namespace {

using namespace std::chrono;

struct Case {
  std::string vendor;
  int domain;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.vendor; }

// The replay graph and a bridge on an ephemeral port, on one domain and vendor.
class LiveBridge {
 public:
  explicit LiveBridge(const Case& c, const std::vector<std::string>& graph_sets = {})
      : env_{{"DDSLAM_DOMAIN_ID", std::to_string(c.domain)}, {"DDSLAM_DDS_VENDOR", c.vendor}},
        bridge_({BinPath("bridge"), "--set", "bridge.address=127.0.0.1", "--set", "bridge.port=0"}, env_),
        graph_(GraphArguments(c, graph_sets), env_) {
    const std::string line = bridge_.WaitForLine("Foxglove WebSocket on ws://127.0.0.1:", seconds(20));
    const size_t at = line.find("127.0.0.1:");
    if (at != std::string::npos) port_ = std::stoi(line.substr(at + 10));
  }
  ~LiveBridge() {
    graph_.Signal(SIGINT);
    bridge_.Signal(SIGINT);
    graph_.WaitForExit(seconds(60));
    bridge_.WaitForExit(seconds(20));
  }
  int port() const { return port_; }
  std::string output() { return bridge_.output(); }

  static std::vector<std::string> GraphArguments(const Case& c, const std::vector<std::string>& sets) {
    std::vector<std::string> argv{BinPath("ddslam"),
                                  "launch",
                                  SourcePath("bringup/replay.yaml"),
                                  "--set",
                                  "dataset=" + SourcePath("config/sim/room.yaml"),
                                  "--set",
                                  "replay.rate=2",
                                  "--set",
                                  "vendor=" + c.vendor,
                                  "--set",
                                  "domain_id=" + std::to_string(c.domain)};
    for (const auto& s : sets) {
      argv.push_back("--set");
      argv.push_back(s);
    }
    return argv;
  }

 private:
  std::map<std::string, std::string> env_;
  ChildProcess bridge_;
  ChildProcess graph_;
  int port_ = 0;
};

// Runs a node script from tools/node; its JSON line parsed.
YAML::Node NodeScript(const std::vector<std::string>& args, std::string& output) {
  std::vector<std::string> argv{"/usr/bin/env", "node"};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess node(argv);
  const int code = node.WaitForExit(seconds(150));
  output = node.output();
  const size_t brace = output.find('{');
  if (code != 0 || brace == std::string::npos) return YAML::Node();
  return YAML::Load(output.substr(brace));
}

// A WebSocket client that subscribes to every channel and then never reads.
int StalledClient(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const int small = 4096;
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) return fd;
  const std::string hello =
      "GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
      "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n";
  ::send(fd, hello.data(), hello.size(), 0);
  std::string subscribe = "{\"op\":\"subscribe\",\"subscriptions\":[";
  for (int id = 1; id <= 40; ++id)
    subscribe += (id > 1 ? "," : "") + std::string("{\"id\":") + std::to_string(id) +
                 ",\"channelId\":" + std::to_string(id) + "}";
  subscribe += "]}";
  std::string frame{static_cast<char>(0x81),
                    static_cast<char>(0x80 | 126),
                    static_cast<char>(subscribe.size() >> 8),
                    static_cast<char>(subscribe.size() & 0xFF),
                    0,
                    0,
                    0,
                    0};  // a zero mask
  frame += subscribe;
  ::send(fd, frame.data(), frame.size(), 0);
  return fd;
}

class BridgeLive : public ::testing::TestWithParam<Case> {};

TEST_P(BridgeLive, AnIndependentFoxgloveClientDecodesMapAndPoseWhileAnotherClientStalls) {
  LiveBridge live(GetParam());
  ASSERT_GT(live.port(), 0) << live.output();
  const std::string url = "ws://127.0.0.1:" + std::to_string(live.port());
  const int stalled = StalledClient(live.port());
  std::string output;
  const YAML::Node got = NodeScript({SourcePath("tools/node/foxglove_client_check.mjs"), url, "20", "90"}, output);
  ::close(stalled);
  ASSERT_TRUE(got.IsMap()) << output << live.output();
  EXPECT_EQ(got["subprotocol"].as<std::string>(), "foxglove.websocket.v1");
  EXPECT_EQ(got["serverName"].as<std::string>(), "ddslam");
  EXPECT_EQ(got["advertised"]["/map"]["schemaName"].as<std::string>(), "nav_msgs/msg/OccupancyGrid");
  EXPECT_EQ(got["advertised"]["/map"]["schemaEncoding"].as<std::string>(), "ros2msg");
  EXPECT_EQ(got["advertised"]["/scan"]["schemaName"].as<std::string>(), "sensor_msgs/msg/LaserScan");
  EXPECT_EQ(got["errors"].size(), 0u) << output;
  const YAML::Node map = got["map"];
  EXPECT_EQ(map["frame"].as<std::string>(), "map");
  EXPECT_NEAR(map["resolution"].as<double>(), 0.1, 1e-6);  // config/sim/room.yaml's map
  EXPECT_EQ(map["dataLength"].as<int>(), map["width"].as<int>() * map["height"].as<int>());
  EXPECT_GT(map["knownCells"].as<int>(), 500);
  EXPECT_GE(got["poses"].as<int>(), 20);
  EXPECT_EQ(got["pose"]["frame"].as<std::string>(), "map");
  EXPECT_TRUE(std::isfinite(got["pose"]["x"].as<double>()));
  EXPECT_NEAR(got["pose"]["qw"].as<double>() * got["pose"]["qw"].as<double>() +
                  got["pose"]["qz"].as<double>() * got["pose"]["qz"].as<double>(),
              1.0, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Vendors, BridgeLive, ::testing::Values(Case{"cyclonedds", 121}, Case{"fastdds", 122}),
                         [](const auto& p) { return p.param.vendor; });

// Pixels of one colour class in a BGR image.
int Count(const cv::Mat& image, const std::function<bool(int b, int g, int r)>& is) {
  int n = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      n += is(p[0], p[1], p[2]);
    }
  return n;
}

// Opens the page in headless Chromium and returns the screenshot, once the page has drawn a map,
// scans and poses (with `landmarks`, also a landmark map); `got` is what the page reported.
cv::Mat Screenshot(const LiveBridge& live, bool landmarks, YAML::Node& got) {
  const std::string png = ::testing::TempDir() + "ddslam_page_" + std::to_string(getpid()) + ".png";
  std::string output;
  std::vector<std::string> args{SourcePath("tools/node/page_screenshot.mjs"),
                                "http://127.0.0.1:" + std::to_string(live.port()) + "/", png, "90"};
  if (landmarks) args.push_back("--landmarks");
  got = NodeScript(args, output);
  EXPECT_TRUE(got.IsMap()) << output;
  return got.IsMap() ? cv::imread(png, cv::IMREAD_COLOR) : cv::Mat();
}

TEST(BridgePage, HeadlessChromiumDrawsTheLiveMapScanPoseAndTrail) {
  LiveBridge live({"cyclonedds", 123});
  ASSERT_GT(live.port(), 0) << live.output();
  YAML::Node got;
  const cv::Mat shot = Screenshot(live, false, got);
  ASSERT_FALSE(shot.empty()) << live.output();
  EXPECT_GE(got["maps"].as<int>(), 1);
  // The page's palette: occupied cells dark grey to black, unknown #c8c8c8, the scan green
  // (#12a84b), the trail red (#e0301e), the pose blue (#1f5fd6).
  const int occupied = Count(shot, [](int b, int g, int r) { return r < 90 && g < 90 && b < 90; });
  const int unknown = Count(shot, [](int b, int g, int r) { return r == 200 && g == 200 && b == 200; });
  const int scan = Count(shot, [](int b, int g, int r) { return g > 130 && r < 60 && b < 110 && b > 40; });
  const int trail = Count(shot, [](int b, int g, int r) { return r > 190 && g < 90 && b < 70; });
  const int pose = Count(shot, [](int b, int g, int r) { return b > 180 && r < 70 && g > 60 && g < 130; });
  EXPECT_GT(occupied, 300) << "walls";
  EXPECT_GT(unknown, shot.total() / 10) << "the map's unknown cells";
  EXPECT_GT(scan, 50) << "scan points";
  EXPECT_GT(trail, 10) << "trail";
  EXPECT_GT(pose, 10) << "pose arrow";
}

TEST(BridgePage, HeadlessChromiumDrawsFastSlamsLandmarksWithTheirEllipses) {
  LiveBridge live({"cyclonedds", 126}, {"slam.backend=fastslam", "fastslam.grid.enabled=true"});
  ASSERT_GT(live.port(), 0) << live.output();
  YAML::Node got;
  const cv::Mat shot = Screenshot(live, true, got);
  ASSERT_FALSE(shot.empty()) << live.output();
  EXPECT_GE(got["landmarks"].as<int>(), 3);
  // Landmarks and their ellipses in the page's orange (#f08c00), and the map under them.
  const int orange = Count(shot, [](int b, int g, int r) { return r > 220 && g > 110 && g < 170 && b < 40; });
  EXPECT_GT(orange, 25 * got["landmarks"].as<int>()) << "landmark marks and ellipses";
  EXPECT_GT(Count(shot, [](int b, int g, int r) { return r < 90 && g < 90 && b < 90; }), 100) << "walls";
}

}  // namespace
}  // namespace ddslam::testing
