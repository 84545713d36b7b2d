// ddslam_bench_live_latency: how long the live graph takes from a scan leaving the driver to its
// pose coming back. Subscribes /scan_raw (what the driver sends) and /pose (what the backend
// publishes for the scan of the same stamp) in one process, so both arrival times are on one
// clock; prints the count of scans seen and posed and the latency percentiles at SIGINT or after
// --duration-s.
//   ddslam_bench_live_latency [--duration-s S] [--set dds.domain_id=N] ...
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <vector>

#include "common/topics.hpp"
#include "geometry_msgs.h"
#include "runtime/component.hpp"
#include "runtime/msg_conversions.hpp"
#include "sensor_msgs.h"
#include "transport/node.hpp"

namespace {

using namespace ddslam;
using Clock = std::chrono::steady_clock;

// What the tool reads from configuration.
struct LatencyConfig {
  double duration_s = 0;  // 0: until SIGINT
};

int64_t Key(const builtin_interfaces::msg::dds_::Time_& t) {
  return static_cast<int64_t>(t.sec()) * 1000000000 + static_cast<int64_t>(t.nanosec());
}

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

int Measure(const LatencyConfig& config, ComponentContext& context) {
  transport::Node node(context.transport());
  context.OnStop([&node] { node.Stop(); });
  std::map<int64_t, Clock::time_point> sent;
  std::vector<double> latency_ms;
  size_t scans = 0, poses = 0;
  node.Subscribe<sensor_msgs::msg::dds_::LaserScan_>(topics::kScanRaw, transport::QosProfile::kSensor,
                                                     [&](const auto& m, const auto&) {
                                                       ++scans;
                                                       sent[Key(m.header().stamp())] = Clock::now();
                                                     });
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>(
      topics::kPose, transport::QosProfile::kState, [&](const auto& m, const auto&) {
        ++poses;
        const auto it = sent.find(Key(m.header().stamp()));
        if (it == sent.end()) return;
        latency_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - it->second).count());
        sent.erase(sent.begin(), std::next(it));
      });
  if (config.duration_s > 0) {
    node.SpinUntil([] { return false; }, std::chrono::duration_cast<std::chrono::nanoseconds>(
                                             std::chrono::duration<double>(config.duration_s)));
  } else {
    node.Spin();
  }
  std::printf("scans %zu, poses %zu, matched %zu; scan -> pose latency ms: p50 %.2f, p95 %.2f, p99 %.2f, max %.2f\n",
              scans, poses, latency_ms.size(), Percentile(latency_ms, 0.5), Percentile(latency_ms, 0.95),
              Percentile(latency_ms, 0.99), Percentile(latency_ms, 1.0));
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return RunComponent<LatencyConfig>(
      argc, argv,
      {"ddslam_bench_live_latency", "Scan (/scan_raw) to pose (/pose) latency of the live graph.", "",
       [](const ConfigTree& tree) {
         LatencyConfig c;
         ConfigSection(tree, "latency").Get("duration_s", c.duration_s, 0.0, 1e6);
         return c;
       },
       Measure});
}
