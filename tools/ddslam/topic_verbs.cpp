// `ddslam topic list|echo|hz`. These read raw CDR through the transport's byte-level readers and
// decode it with the run-time IDL schema, so they work for any known type from any DDS peer.
#include "topic_verbs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <iostream>
#include <map>
#include <numeric>

#include "cli_args.hpp"
#include "cli_node.hpp"
#include "runtime/component.hpp"
#include "transport/cdr_walker.hpp"
#include "transport/idl_schema.hpp"
#include "transport/node.hpp"
#include "transport/topic_names.hpp"

namespace ddslam::cli {
namespace {

using namespace std::chrono;

// Options of the topic verbs (flags are parsed here; dds.* comes through the usual layers).
struct TopicOptions {
  std::string verb;
  bool once = false;
  int64_t count = 0;        // echo/hz: stop after this many messages (0: until Ctrl-C)
  double wait_s = -1;       // list: discovery window; echo/hz: how long to wait for a publisher
  double duration_s = 0;    // hz: stop after this long (0: until Ctrl-C or count)
  size_t array_limit = 32;  // echo: elements shown per array (0: all)
  size_t window = 1000;     // hz: intervals in the statistics window
  std::string type;         // echo/hz: DDS type name, when discovery should not be asked
  std::string qos;          // echo/hz: reader QoS profile; empty: fitted to the publishers
};

nanoseconds Seconds(double s) { return duration_cast<nanoseconds>(duration<double>(s)); }

struct TopicSummary {
  std::string type;
  int publishers = 0;
  int subscribers = 0;
};

std::map<std::string, TopicSummary> Summarize(const std::vector<transport::DiscoveredEndpoint>& endpoints) {
  std::map<std::string, TopicSummary> topics;
  for (const auto& e : endpoints) {
    const auto ros = transport::RosTopicName(e.dds_topic);
    auto& t = topics[ros ? *ros : e.dds_topic];
    t.type = idl::RosTypeName(e.dds_type);
    (e.is_writer ? t.publishers : t.subscribers)++;
  }
  return topics;
}

int List(const TopicOptions& o, CliNode& cli) {
  transport::Node& node = cli.node();
  const double window_s = o.wait_s < 0 ? 2.0 : o.wait_s;
  node.SpinUntil([] { return false; }, Seconds(window_s));  // discovery window
  cli.watch().CheckNow(window_s);
  for (const auto& [name, t] : Summarize(node.participant().DiscoveredEndpoints())) {
    std::cout << name << " [" << t.type << "] " << t.publishers << " publisher" << (t.publishers == 1 ? "" : "s")
              << ", " << t.subscribers << " subscriber" << (t.subscribers == 1 ? "" : "s") << "\n";
  }
  return kExitOk;
}

// Waits for a publisher of `topic` and returns a reader whose QoS fits it (latched publishers get a
// reliable transient-local reader, so the latest map arrives at once).
std::unique_ptr<transport::SampleReader> OpenReader(const TopicOptions& o, const std::string& topic,
                                                    transport::Node& node, const idl::StructDef*& schema) {
  // A relative name is taken in the CLI's namespace (dds.namespace), as a node's would be.
  const std::string dds_topic = transport::DdsTopicName(node.Resolve(topic));
  std::vector<transport::DiscoveredEndpoint> writers;
  const auto find_writers = [&] {
    writers.clear();
    for (const auto& e : node.participant().DiscoveredEndpoints()) {
      if (e.is_writer && e.dds_topic == dds_topic) writers.push_back(e);
    }
    return !writers.empty();
  };
  std::string type = o.type;
  bool latched = false;
  if (node.SpinUntil(find_writers, Seconds(o.wait_s < 0 ? 10.0 : o.wait_s))) {
    if (type.empty()) type = writers.front().dds_type;
    latched = std::all_of(writers.begin(), writers.end(), [](const auto& w) { return w.transient_local; });
  } else if (type.empty()) {
    throw std::runtime_error("no publisher of " + topic + " appeared on domain " +
                             std::to_string(node.participant().domain_id()) + " (give --type to subscribe anyway)");
  }
  schema = idl::Schema::Builtin().Find(type);
  if (schema == nullptr) throw std::runtime_error(topic + " has type " + type + ", which ddslam has no IDL for");
  auto profile = latched ? transport::QosProfile::kLatched : transport::QosProfile::kSensor;
  if (!o.qos.empty()) {
    const auto chosen = transport::ParseQosProfile(o.qos);
    if (!chosen) throw ConfigError("--qos " + o.qos + ": expected sensor, lossless, latched or state");
    profile = *chosen;
  }
  const auto qos = transport::ReaderQos(profile);
  return node.participant().CreateReader({dds_topic, type, qos}, node.wake());
}

int Echo(const TopicOptions& o, const std::string& topic, transport::Node& node) {
  const idl::StructDef* schema = nullptr;
  auto reader = OpenReader(o, topic, node, schema);
  const int64_t wanted = o.once ? 1 : o.count;
  int64_t printed = 0;
  int64_t malformed = 0;
  std::vector<transport::ReceivedSample> samples;
  const auto drain = [&] {
    samples.clear();
    reader->Take(samples, SIZE_MAX);
    for (const auto& s : samples) {
      std::string yaml;
      const auto result = idl::DecodeToYaml(*schema, s.cdr.data(), s.cdr.size(), {o.array_limit}, yaml);
      if (!result.ok) {
        ++malformed;
        std::cerr << "malformed " << idl::RosTypeName(schema->full_name) << " sample on " << topic << ": "
                  << result.Describe() << "\n";
        continue;
      }
      std::cout << yaml << "---" << std::endl;
      if (wanted > 0 && ++printed >= wanted) return true;
    }
    return false;
  };
  node.SpinUntil(drain, nanoseconds::max());
  return malformed == 0 || printed > 0 ? kExitOk : kExitBadInput;
}

int Hz(const TopicOptions& o, const std::string& topic, transport::Node& node) {
  const idl::StructDef* schema = nullptr;
  auto reader = OpenReader(o, topic, node, schema);
  std::deque<steady_clock::time_point> arrivals;
  std::deque<size_t> sizes;
  int64_t total = 0;
  const auto report = [&] {
    if (arrivals.size() < 2) {
      std::cout << "no new messages" << std::endl;
      return;
    }
    std::vector<double> intervals;
    for (size_t i = 1; i < arrivals.size(); ++i)
      intervals.push_back(duration<double>(arrivals[i] - arrivals[i - 1]).count());
    const double mean =
        std::accumulate(intervals.begin(), intervals.end(), 0.0) / static_cast<double>(intervals.size());
    double var = 0;
    for (double v : intervals) var += (v - mean) * (v - mean);
    const double stddev = std::sqrt(var / static_cast<double>(intervals.size()));
    const auto [mn, mx] = std::minmax_element(intervals.begin(), intervals.end());
    const double mean_bytes = std::accumulate(sizes.begin(), sizes.end(), 0.0) / static_cast<double>(sizes.size());
    const auto [smin, smax] = std::minmax_element(sizes.begin(), sizes.end());
    std::printf(
        "average rate: %.3f Hz\n\tmin: %.4fs max: %.4fs std dev: %.5fs window: %zu\n"
        "\tsize: mean %.0f B min %zu B max %zu B\n",
        1.0 / mean, *mn, *mx, stddev, intervals.size() + 1, mean_bytes, *smin, *smax);
    std::fflush(stdout);
  };
  node.AddTimer(seconds(1), report);
  std::vector<transport::ReceivedSample> samples;
  const auto start = steady_clock::now();
  const auto drain = [&] {
    samples.clear();
    reader->Take(samples, SIZE_MAX);
    const auto now = steady_clock::now();
    for (const auto& s : samples) {
      arrivals.push_back(now);
      sizes.push_back(s.cdr.size());
      if (arrivals.size() > o.window + 1) {
        arrivals.pop_front();
        sizes.pop_front();
      }
      ++total;
    }
    if (o.count > 0 && total >= o.count) return true;
    return o.duration_s > 0 && now - start >= Seconds(o.duration_s);
  };
  node.SpinUntil(drain, nanoseconds::max());
  report();
  return kExitOk;
}

}  // namespace

int TopicMain(int argc, char** argv) {
  TopicOptions options;
  if (argc < 2) {
    std::cerr << "usage: ddslam topic list|echo|hz ... (see ddslam topic VERB --help)\n";
    return kExitConfig;
  }
  options.verb = argv[1];
  if (options.verb != "list" && options.verb != "echo" && options.verb != "hz") {
    std::cerr << "ddslam topic: unknown verb '" << options.verb << "' (list, echo, hz)\n";
    return kExitConfig;
  }
  // Verb flags are taken out here; the rest (--config, --set, --log-level, TOPIC) goes to the skeleton.
  CliArgs args(argc - 1, argv + 1);
  try {
    options.once = args.Flag("--once");
    options.count = args.Integer("--count", options.count, 0, INT64_MAX);
    options.wait_s = args.Number("--wait-s", options.wait_s);
    options.duration_s = args.Number("--duration-s", options.duration_s);
    options.array_limit = static_cast<size_t>(args.Integer("--array-limit", 32, 0, INT32_MAX));
    options.window = static_cast<size_t>(args.Integer("--window", 1000, 2, INT32_MAX));
    options.type = args.Value("--type").value_or("");
    options.qos = args.Value("--qos").value_or("");
  } catch (const std::invalid_argument& e) {
    std::cerr << "ddslam topic " << options.verb << ": bad option: " << e.what() << "\n";
    return kExitConfig;
  }
  std::vector<char*> rest = args.Rest();
  rest[0] = argv[0];
  const std::string name = "ddslam topic " + options.verb;
  const std::string summary =
      options.verb == "list" ? "Lists topics seen through discovery. Flags: --wait-s S (default 2)."
      : options.verb == "echo"
          ? "Prints messages as YAML. Flags: --once, --count N, --array-limit N (0: all), "
            "--wait-s S, --type DDS_TYPE, --qos PROFILE."
          : "Measures rate, jitter and size. Flags: --count N, --duration-s S, --window N, --qos PROFILE.";
  return RunComponent<TopicOptions>(
      static_cast<int>(rest.size()), rest.data(),
      {name, summary, options.verb == "list" ? "" : "TOPIC", [&](const ConfigTree&) { return options; },
       [](TopicOptions& o, ComponentContext& context) {
         CliNode cli(context);
         if (o.verb == "list") return List(o, cli);
         const std::string& topic = context.arguments().front();
         return o.verb == "echo" ? Echo(o, topic, cli.node()) : Hz(o, topic, cli.node());
       }});
}

}  // namespace ddslam::cli
