// ddslam_scan_peer: a real DDS process for the integration tests. It publishes numbered LaserScans
// (or receives and checks them) through the project's transport, on the vendor and domain given by
// the usual dds.* keys, and reports what happened on stdout in lines the tests wait for.
//
//   publish:   waits for `subscribers` matches, sends `count` scans at `rate_hz` (0 = as fast as the
//              QoS lets it), prints "published N", then stays until every subscriber has left.
//   subscribe: receives until `count` scans arrived or `timeout_s` passed; checks every scan's
//              content against its sequence number; optional busy `work_ms` per scan (a slow
//              consumer); prints "received N missing M corrupt K" and exits 0 only if all arrived.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <set>
#include <thread>

#include "runtime/component.hpp"
#include "sensor_msgs.h"
#include "std_msgs.h"
#include "transport/node.hpp"

namespace {

using ddslam::ConfigSection;
using ddslam::ConfigTree;
using sensor_msgs::msg::dds_::LaserScan_;
using namespace std::chrono;

// Parameters of one peer run.
struct PeerConfig {
  std::string mode = "publish";
  std::string topic = "/scan";
  std::string qos = "sensor";
  int64_t count = 10;
  double rate_hz = 0.0;
  int64_t beams = 1081;
  int64_t subscribers = 1;  // matches to wait for before publishing
  int64_t linger_for = -1;  // subscribers that must have arrived and all gone before exiting (-1: subscribers)
  double work_ms = 0.0;
  double timeout_s = 30.0;
  // Best-effort only: samples sent before this reader's side of the match completed may be lost
  // (discovery is not symmetric in time); at most this many leading samples may be missing.
  int64_t startup_loss = 0;
};

constexpr const char* kReadyTopic = "ddslam_scan_peer/ready";  // relative: in the peer's namespace

nanoseconds Seconds(double s) { return duration_cast<nanoseconds>(duration<double>(s)); }

PeerConfig Load(const ConfigTree& tree) {
  PeerConfig c;
  const ConfigSection s(tree, "peer");
  s.Get("mode", c.mode);
  s.Get("topic", c.topic);
  s.Get("qos", c.qos);
  s.Get("count", c.count, 1, 1000000);
  s.Get("rate_hz", c.rate_hz, 0.0, 10000.0);
  s.Get("beams", c.beams, 1, 100000);
  s.Get("subscribers", c.subscribers, 0, 100);
  s.Get("linger_for", c.linger_for, -1, 100);
  if (c.linger_for < 0) c.linger_for = c.subscribers;
  s.Get("work_ms", c.work_ms, 0.0, 1000.0);
  s.Get("timeout_s", c.timeout_s, 0.1, 3600.0);
  s.Get("startup_loss", c.startup_loss, 0, 1000);
  if (c.mode != "publish" && c.mode != "subscribe") s.Fail("mode", "expected publish or subscribe");
  if (!ddslam::transport::ParseQosProfile(c.qos)) s.Fail("qos", "expected sensor, lossless, latched or state");
  return c;
}

// Scan number `seq`: every range is derived from seq and the beam index, so any corruption shows.
LaserScan_ MakeScan(uint32_t seq, int64_t beams) {
  LaserScan_ scan;
  scan.header().frame_id("laser");
  scan.header().stamp().sec(static_cast<int32_t>(seq));
  scan.header().stamp().nanosec(seq * 7u % 1000000000u);
  scan.angle_min(-2.35619f);
  scan.angle_max(2.35619f);
  scan.angle_increment(4.71239f / static_cast<float>(beams));
  scan.scan_time(0.025f);
  scan.range_min(0.05f);
  scan.range_max(30.0f);
  scan.ranges().resize(static_cast<size_t>(beams));
  for (int64_t i = 0; i < beams; ++i) {
    scan.ranges()[static_cast<size_t>(i)] = static_cast<float>(seq % 1000) * 0.01f + static_cast<float>(i) * 0.001f;
  }
  return scan;
}

bool ScanIsIntact(const LaserScan_& scan) {
  const uint32_t seq = static_cast<uint32_t>(scan.header().stamp().sec());
  const LaserScan_ expected = MakeScan(seq, static_cast<int64_t>(scan.ranges().size()));
  return scan == expected;
}

int Publish(const PeerConfig& c, ddslam::transport::Node& node) {
  auto pub = node.CreatePublisher<LaserScan_>(c.topic, *ddslam::transport::ParseQosProfile(c.qos));
  const size_t wanted = static_cast<size_t>(c.subscribers);
  if (!node.SpinUntil([&] { return pub->MatchedCount() >= wanted; }, Seconds(c.timeout_s))) {
    std::cout << "no subscriber matched within " << c.timeout_s << " s" << std::endl;
    return 1;
  }
  // Discovery is asymmetric in time (a Fast DDS writer can match a Cyclone reader seconds before the
  // reader matches it), so the stream starts only when every expected subscriber said it is ready.
  std::set<std::string> ready;
  node.Subscribe<std_msgs::msg::dds_::Header_>(
      kReadyTopic, ddslam::transport::QosProfile::kLatched, [&](const std_msgs::msg::dds_::Header_& h, const auto&) {
        if (h.frame_id() == c.topic)
          ready.insert(std::to_string(h.stamp().sec()) + "/" + std::to_string(h.stamp().nanosec()));
      });
  if (!node.SpinUntil([&] { return ready.size() >= wanted; }, Seconds(c.timeout_s))) {
    std::cout << "subscribers did not report ready within " << c.timeout_s << " s" << std::endl;
    return 1;
  }
  std::cout << "matched " << pub->MatchedCount() << std::endl;
  const auto period = c.rate_hz > 0 ? duration_cast<steady_clock::duration>(duration<double>(1.0 / c.rate_hz))
                                    : steady_clock::duration::zero();
  auto next = steady_clock::now();
  int64_t failed = 0;
  // Subscribers that have arrived so far (sum of increases of the match count).
  size_t arrived = pub->MatchedCount();
  size_t last_matched = arrived;
  const auto subscribers_came_and_went = [&] {
    const size_t now_matched = pub->MatchedCount();
    if (now_matched > last_matched) arrived += now_matched - last_matched;
    last_matched = now_matched;
    return c.linger_for > 0 && arrived >= static_cast<size_t>(c.linger_for) && now_matched == 0;
  };
  int64_t sent = 0;
  for (int64_t i = 0; i < c.count && !node.stopped() && !subscribers_came_and_went(); ++i, ++sent) {
    if (period.count() > 0) {
      std::this_thread::sleep_until(next);  // pacing of a 40 Hz sensor, not synchronisation
      next += period;
    }
    const auto write_start = steady_clock::now();
    if (!pub->Publish(MakeScan(static_cast<uint32_t>(i), c.beams))) {
      ++failed;
      std::cout << "write " << i << " failed after "
                << duration<double, std::milli>(steady_clock::now() - write_start).count() << " ms" << std::endl;
    }
  }
  std::cout << "published " << sent - failed << " failed " << failed << std::endl;
  // Stay (serving retransmissions and late joiners) until the expected subscribers came and went.
  node.SpinUntil([&] { return subscribers_came_and_went() || c.linger_for == 0; }, Seconds(c.timeout_s));
  return failed == 0 ? 0 : 1;
}

int Subscribe(const PeerConfig& c, ddslam::transport::Node& node) {
  std::set<uint32_t> seen;
  int64_t corrupt = 0;
  int64_t duplicates = 0;
  steady_clock::time_point matched_at{};
  double first_after_match_ms = -1;
  auto& sub = node.Subscribe<LaserScan_>(
      c.topic, *ddslam::transport::ParseQosProfile(c.qos), [&](const LaserScan_& scan, const auto&) {
        if (first_after_match_ms < 0 && matched_at != steady_clock::time_point{}) {
          first_after_match_ms = duration<double, std::milli>(steady_clock::now() - matched_at).count();
        }
        if (!ScanIsIntact(scan)) ++corrupt;
        if (!seen.insert(static_cast<uint32_t>(scan.header().stamp().sec())).second) ++duplicates;
        if (c.work_ms > 0) {  // simulated processing: a consumer slower than the producer
          const auto until = steady_clock::now() + duration<double, std::milli>(c.work_ms);
          volatile double sink = 0;
          while (steady_clock::now() < until) sink = sink + std::sqrt(static_cast<double>(seen.size()));
        }
      });
  const auto deadline = Seconds(c.timeout_s);
  std::cout << "waiting for a publisher" << std::endl;
  if (!node.SpinUntil([&] { return sub.MatchedCount() > 0; }, deadline)) {
    if (node.stopped()) return 0;  // a requested stop is a clean exit
    std::cout << "no publisher matched within " << c.timeout_s << " s" << std::endl;
    return 1;
  }
  matched_at = steady_clock::now();
  // Tell the publisher this reader is matched (an id unique to this process).
  auto ready = node.CreatePublisher<std_msgs::msg::dds_::Header_>(kReadyTopic, ddslam::transport::QosProfile::kLatched);
  std_msgs::msg::dds_::Header_ hello;
  hello.frame_id(c.topic);
  hello.stamp().sec(static_cast<int32_t>(getpid()));
  hello.stamp().nanosec(static_cast<uint32_t>(steady_clock::now().time_since_epoch().count() % 1000000000));
  ready->Publish(hello);
  std::cout << "subscribed" << std::endl;
  const uint32_t last = static_cast<uint32_t>(c.count - 1);
  const auto all_seen = [&] { return seen.size() >= static_cast<size_t>(c.count) || seen.count(last) > 0; };
  // The same hello again every second until the stream starts: over a lossy link the one latched
  // sample has been seen to reach a Fast DDS writer's reader only after more than 90 s
  // (docs/reliability.md); the publisher counts each process once (its pid and this stamp).
  const auto end = steady_clock::now() + deadline;
  while (seen.empty() && steady_clock::now() < end && !node.stopped()) {
    if (node.SpinUntil([&] { return !seen.empty(); }, std::chrono::seconds(1))) break;
    ready->Publish(hello);
  }
  node.SpinUntil(all_seen, std::max(steady_clock::duration::zero(), end - steady_clock::now()));
  const int64_t missing = c.count - static_cast<int64_t>(seen.size());
  // Gaps after the first sample that arrived: losses in steady state.
  const int64_t gaps =
      seen.empty() ? c.count
                   : static_cast<int64_t>(*seen.rbegin() - *seen.begin() + 1) - static_cast<int64_t>(seen.size());
  const int64_t leading = seen.empty() ? c.count : static_cast<int64_t>(*seen.begin());
  std::cout << "received " << seen.size() << " missing " << missing << " gaps " << gaps << " leading " << leading
            << " corrupt " << corrupt << " duplicates " << duplicates << " rejected " << sub.rejected_count()
            << " repeated " << sub.repeated_count() << " first_after_match_ms " << first_after_match_ms << std::endl;
  const bool complete = gaps == 0 && leading <= c.startup_loss && seen.count(last) > 0;
  return complete && corrupt == 0 && duplicates == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return ddslam::RunComponent<PeerConfig>(
      argc, argv,
      {"ddslam_scan_peer", "Integration-test peer: publishes or checks numbered LaserScans.", "", Load,
       [](PeerConfig& config, ddslam::ComponentContext& context) {
         ddslam::transport::Node node(context.transport());
         context.OnStop([&node] { node.Stop(); });
         return config.mode == "publish" ? Publish(config, node) : Subscribe(config, node);
       }});
}
