// `ddslam replay DATASET [flags]`: the replay component (components/replay) run in this process, its
// flags spelled as the replay.* keys they set (ddslam config list replay).
#include "replay_verb.hpp"

#include <string>
#include <vector>

#include "replay/replay.hpp"

namespace ddslam::cli {
namespace {

// One flag: the key it sets, whether it takes a value, and whether that value is text (quoted for YAML).
struct FlagKey {
  const char* flag;
  const char* key;
  bool takes_value;
  bool text;
};

constexpr FlagKey kFlags[] = {
    {"--rate", "rate", true, true},
    {"--lossless", "lossless", false, false},
    {"--start", "start_s", true, false},
    {"--duration", "duration_s", true, false},
    {"--quiet", "quiet", false, false},
    {"--wait-subscribers", "wait_subscribers", true, false},
    {"--wait-s", "wait_s", true, false},
    {"--format", "format", true, true},
    {"--robot", "robot", true, false},
    {"--file-order", "file_order", false, false},
    {"--wait-for", "wait_for", true, true},
    {"--synthetic-scan-period", "synthetic_scan_period_s", true, false},
    {"--laser-mount", "laser_mount", true, true},
    {"--calibration", "calibration", true, true},
    {"--compressed", "compressed", false, false},
    {"--fps", "image_rate_hz", true, false},
    {"--stamps", "stamps_file", true, true},
    {"--scan-topic", "scan_topic", true, true},
    {"--odom-topic", "odom_topic", true, true},
    {"--image-topic", "image_topic", true, true},
    {"--no-odometry", "withhold_odometry", false, false},
    {"--no-imu", "withhold_imu", false, false},
};

// 'text' for YAML, so that a path or a list of topics stays one word.
std::string Quoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

const FlagKey* FindFlag(const std::string& arg) {
  for (const FlagKey& f : kFlags) {
    if (arg == f.flag) return &f;
  }
  return nullptr;
}

// The argument list with every replay flag turned into `--set replay.KEY=VALUE` and DATASET into
// `--set replay.dataset=DATASET`; the component's own options (--set, --config, --help, ...) pass.
std::vector<std::string> AsKeys(int argc, char** argv) {
  std::vector<std::string> out{argv[0]};
  const auto set = [&out](const std::string& key, const std::string& value) {
    out.push_back("--set");
    out.push_back("replay." + key + "=" + value);
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_next = i + 1 < argc;
    if (const FlagKey* f = FindFlag(arg); f && (!f->takes_value || has_next)) {
      if (!f->takes_value) {
        set(f->key, "true");
      } else {
        const std::string value = argv[++i];
        set(f->key, f->text ? Quoted(value) : value);
      }
    } else if (arg == "--bad-lines" && has_next) {  // stop | skip
      set("bad_lines", Quoted(argv[++i]));
    } else if (arg == "--skip-bad-lines") {
      set("bad_lines", "skip");
    } else if (arg == "--sort-stamps") {  // the default since logs are read in stamp order; still accepted
    } else if ((arg == "--set" || arg == "--config") && has_next) {
      out.push_back(arg);
      out.push_back(argv[++i]);
    } else if (!arg.empty() && arg[0] != '-') {
      set("dataset", Quoted(arg));
    } else {
      out.push_back(arg);
    }
  }
  return out;
}

// The verb's --help: what it does, then each flag with the key it sets.
std::string Usage() {
  std::string usage =
      "ddslam replay DATASET [flags]: publishes a dataset (a CARMEN or CoreSLAM log, an MRCLAM directory, a "
      "simulated world, a rosbag2 bag, an image folder or a video) as a robot's drivers would, with its original "
      "stamps. Each flag sets a replay.* key (ddslam config explain replay.KEY):";
  for (const FlagKey& f : kFlags) {
    usage += std::string(" ") + f.flag + (f.takes_value ? " V" : "") + " (" + f.key + "),";
  }
  return usage + " --bad-lines stop|skip (bad_lines), --skip-bad-lines (bad_lines: skip).";
}

}  // namespace

int ReplayMain(int argc, char** argv) {
  std::vector<std::string> args = AsKeys(argc, argv);
  std::vector<char*> pointers;
  for (std::string& a : args) pointers.push_back(a.data());
  return replay::ReplayProcessMain(static_cast<int>(pointers.size()), pointers.data(), "ddslam replay", Usage());
}

}  // namespace ddslam::cli
