// `ddslam record` (see record_verb.hpp).
#include "record_verb.hpp"

#include <chrono>
#include <iostream>

#include "cli_args.hpp"
#include "cli_node.hpp"
#include "recorder.hpp"
#include "runtime/component.hpp"
#include "transport/node.hpp"

namespace ddslam::cli {
namespace {

// What to record and for how long.
struct RecordOptions {
  rosbag::RecorderOptions recorder;
  double duration_s = 0;  // 0: until Ctrl-C
};

int Record(const RecordOptions& o, const std::string& path, transport::Node& node) {
  std::unique_ptr<rosbag::Recorder> recorder;
  try {
    recorder = std::make_unique<rosbag::Recorder>(path, o.recorder, node);
  } catch (const std::runtime_error& e) {
    std::cerr << "ddslam record: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::cerr << "ddslam record: recording " << (o.recorder.all ? "every topic" : "the named topics") << " to " << path
            << " (Ctrl-C stops)\n";
  recorder->Discover();
  const auto limit =
      o.duration_s > 0
          ? std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(o.duration_s))
          : std::chrono::nanoseconds::max();
  node.SpinUntil([] { return false; }, limit);
  node.SpinSome();  // what has arrived by now
  try {
    recorder->Close();
  } catch (const std::runtime_error& e) {
    std::cerr << "ddslam record: " << e.what() << "\n";
    return kExitFailure;
  }
  std::cout << "recorded " << recorder->recorded() << " messages on " << recorder->topic_count() << " topics to "
            << path << "; malformed (not recorded) " << recorder->malformed();
  for (const auto& t : recorder->unknown_types()) std::cout << "; not recorded (no IDL): " << t;
  std::cout << std::endl;
  return kExitOk;
}

}  // namespace

int RecordMain(int argc, char** argv) {
  RecordOptions options;
  CliArgs args(argc, argv);
  try {
    options.recorder.all = args.Flag("--all");
    options.duration_s = args.Number("--duration-s", 0);
    const std::string compression = args.Value("--compression").value_or("zstd");
    if (compression != "zstd" && compression != "lz4" && compression != "none")
      throw std::invalid_argument("--compression: zstd, lz4 or none");
    options.recorder.writer.compression = compression == "none" ? "" : compression;
    if (!(options.duration_s >= 0)) throw std::invalid_argument("--duration-s must be >= 0");
  } catch (const std::invalid_argument& e) {
    std::cerr << "ddslam record: bad option: " << e.what() << "\n";
    return kExitConfig;
  }
  std::vector<char*> rest = args.Rest();
  return RunComponent<RecordOptions>(
      static_cast<int>(rest.size()), rest.data(),
      {"ddslam record",
       "Records topics into an MCAP file (ros2 profile, cdr, ros2msg schemas, offered QoS; chunked with CRCs "
       "and a summary). Usage: ddslam record OUT.mcap [TOPIC...] [--all] [--compression zstd|lz4|none] "
       "[--duration-s S]. Ctrl-C finishes the file.",
       "OUT.mcap [TOPIC...]", [&](const ConfigTree&) { return options; },
       [](RecordOptions& o, ComponentContext& context) -> int {
         const auto& arguments = context.arguments();
         o.recorder.topics.assign(arguments.begin() + 1, arguments.end());
         if (o.recorder.topics.empty() && !o.recorder.all) {
           std::cerr << "ddslam record: name topics or give --all\n";
           return kExitConfig;
         }
         CliNode cli(context);
         transport::Node& node = cli.node();
         return Record(o, arguments.front(), node);
       }});
}

}  // namespace ddslam::cli
