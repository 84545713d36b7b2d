// The command line's verb table (see verb_table.hpp).
#include "verb_table.hpp"

#include <cstring>
#include <iostream>

#include "aruco_verb.hpp"
#include "config_verb.hpp"
#include "eval_verbs.hpp"
#include "launch_verb.hpp"
#include "map_verbs.hpp"
#include "record_verb.hpp"
#include "replay_verb.hpp"
#include "run_verb.hpp"
#include "runtime/component.hpp"
#include "security_verb.hpp"
#include "topic_verbs.hpp"

namespace ddslam::cli {
namespace {

Verb TopicVerb() {
  return Verb{"topic",
              "list|echo|hz ...",
              "topics through DDS discovery: list them, print or measure one",
              {{"list", "[--wait-s S]", "Lists topics and their types seen through discovery.", true},
               {"echo", "TOPIC [--once] [--count N]", "Prints messages of a topic as YAML.", true},
               {"hz", "TOPIC [--count N] [--duration-s S]", "Measures rate, jitter and size of a topic.", true}},
              TopicMain,
              ""};
}

Verb ReplayVerb() {
  return Verb{"replay",
              "DATASET [--rate R | --lossless]",
              "publish a dataset (log, world, images, rosbag2) as drivers would",
              {},
              ReplayMain,
              ""};
}

Verb RunVerb() {
  return Verb{"run", "DATASET [--backend B] [--out DIR]", "the main job: replay, SLAM, map, report", {}, RunMain, ""};
}

Verb RecordVerb() {
  return Verb{
      "record", "OUT.mcap [TOPIC...] [--all]", "record topics into an MCAP file (Foxglove, ros2 bag)", {}, RecordMain,
      ""};
}

Verb LaunchVerb() {
  return Verb{"launch", "GRAPH.yaml [--set k=v]", "start a process graph (bringup/*.yaml)", {}, LaunchMain, ""};
}

Verb MapVerb() {
  return Verb{
      "map",
      "save|info|png ...",
      "save the served map, describe or draw a map file",
      {{"save", "PREFIX [--mode M] [--timeout-s T]", "Asks the map server to save PREFIX.yaml + PREFIX.pgm.", true},
       {"info", "FILE.yaml", "Describes a nav2 map file."},
       {"png", "FILE.yaml OUT.png [--trajectory T.tum] [--landmarks L.csv] [--scale N] [--margin-m M] [--whole]",
        "Draws the map, trajectory and landmarks: the known area plus a margin (default 1 m; --whole: the\n"
        "whole grid), a scale bar, the trajectory with its start (green) and end (red), landmarks as\n"
        "crosses. The scale (pixels per cell) is the smallest whole one that makes the long side at least\n"
        "800 pixels, within a budget of 16 million pixels; --scale N sets it."}},
      MapMain,
      ""};
}

Verb EvalVerb() {
  return Verb{
      "eval",
      "ate|rpe|relations|landmarks|consistency|mount ...",
      "accuracy against a reference",
      {{"ate", "EST.tum REF.tum [--per-pose] [--mount X,Y,YAW] [--json]",
        "Absolute trajectory error after SE(2) alignment."},
       {"rpe", "EST.tum REF.tum [--delta D] [--json]", "Relative pose error over D metres (m/m, rad/m)."},
       {"relations", "EST.tum RELATIONS [--mount X,Y,YAW] [--json]", "The Kuemmerle et al. 2009 relations error."},
       {"landmarks", "EST.csv REF [--json]", "Landmark SSE / RMSE after Kabsch alignment."},
       {"consistency", "DATASET TRAJ.tum [--near M] [--cap M] [--skip-bad-lines] [--json]",
        "How well the scans placed by TRAJ agree (no reference needed)."},
       {"mount", "DATASET TRAJ.tum [--skip-bad-lines] [--json]",
        "The laser's mount on the base from TRAJ and the odometry (hand-eye calibration; TRAJ from a run\n"
        "with odometry fusion off)."}},
      EvalMain,
      ""};
}

Verb ArucoVerb() {
  return Verb{
      "aruco",
      "detect IMAGE [--calibration FILE]",
      "the ArUco markers of one image",
      {{"detect", "IMAGE [--dictionary DICT_6X6_250|FILE.yml] [--calibration FILE] [--marker-size-m S] [--plain]",
        "Prints the ArUco markers found in IMAGE (any format OpenCV reads): id, centre and corners in\n"
        "pixels, and with --calibration (a ROS camera_info YAML or OpenCV YAML) the range and bearing "
        "of\n"
        "the marker's centre from the camera (x forward, bearing positive to the left) for markers of "
        "side\n"
        "S (default 0.25 m). --plain uses cv::aruco::detectMarkers with OpenCV's default parameters\n"
        "instead of ddslam's detector (the same as the aruco process)."}},
      ArucoMain,
      ""};
}

Verb ConfigVerb() {
  return Verb{
      "config",
      "list|explain|markdown ...",
      "every process's configuration keys: defaults, units, ranges, meaning",
      {{"list", "[SECTION]",
        "Lists every key of every section (or of SECTION: dds, tinyslam, ...) with its default,\ntype, unit, range "
        "and meaning."},
       {"explain", "KEY",
        "Describes one key (e.g. tinyslam.map.resolution_m) and what config/SECTION.yaml sets it to."},
       {"markdown", "[--check FILE | --write FILE]",
        "Prints the key tables of docs/configuration.md; --check fails when FILE's differ, --write\nreplaces them."}},
      ConfigMain,
      "The keys are declared once, next to the code that reads them; loading, --check-config, these\nlistings and the "
      "docs all come from the declarations.\n"};
}

Verb SecurityVerb() {
  return Verb{"security",
              "create-keystore|create-enclave ...",
              "DDS Security keystores (SROS2's layout)",
              {{"create-keystore", "DIR", "A CA, and the governance signed with it (SROS2's layout)."},
               {"create-enclave", "DIR NAME [--publish T1,T2] [--subscribe T1,T2] [--days N]",
                "An identity for NAME (e.g. /ddslam/tinyslam) with its signed permissions: the ROS topics it may\n"
                "publish / subscribe to (default: all, '*')."}},
              SecurityMain,
              "A process uses its enclave with --set dds.security.enabled=true --set dds.security.keystore=DIR\n"
              "(or ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE=DIR); its enclave is /ddslam/<process>\n"
              "unless dds.security.enclave or ROS_SECURITY_ENCLAVE_OVERRIDE names another.\n"};
}

std::vector<Verb> MakeVerbs() {
  return {TopicVerb(), ReplayVerb(), RunVerb(),   RecordVerb(), LaunchVerb(),
          MapVerb(),   EvalVerb(),   ArucoVerb(), ConfigVerb(), SecurityVerb()};
}

bool IsHelp(const char* arg) { return std::strcmp(arg, "--help") == 0 || std::strcmp(arg, "-h") == 0; }

}  // namespace

const std::vector<Verb>& Verbs() {
  static const std::vector<Verb> verbs = MakeVerbs();
  return verbs;
}

const Verb* FindVerb(const std::string& name) {
  for (const Verb& v : Verbs())
    if (v.name == name) return &v;
  return nullptr;
}

const SubVerb* FindSubVerb(const Verb& verb, const std::string& name) {
  for (const SubVerb& s : verb.sub_verbs)
    if (s.name == name) return &s;
  return nullptr;
}

void PrintUsage() {
  std::cout << "usage: ddslam VERB ...\n\n";
  for (const Verb& v : Verbs()) {
    std::string head = "  " + v.name + " " + v.summary_arguments;
    if (head.size() < 35) head.resize(35, ' ');
    std::cout << head << (head.size() > 35 ? "  " : "") << v.summary << "\n";
  }
  std::cout << "\nEvery verb and sub-verb takes --help; the DDS ones take --config FILE and --set key=value\n"
               "(e.g. --set dds.vendor=fastdds).\n";
}

void PrintGroupUsage(const Verb& verb) {
  std::cout << "usage: ddslam " << verb.name << " VERB ...\n\n";
  for (const SubVerb& s : verb.sub_verbs) {
    std::cout << "  " << s.name << " " << s.arguments << "\n";
    if (!s.description.empty()) {
      std::string indented = "      " + s.description;
      for (size_t at = indented.find('\n'); at != std::string::npos; at = indented.find('\n', at + 7))
        indented.insert(at + 1, "      ");
      std::cout << indented << "\n";
    }
  }
  std::cout << "\nddslam " << verb.name << " VERB --help: one of them.\n";
  if (!verb.footer.empty()) std::cout << "\n" << verb.footer;
}

std::string UsageLine(const std::string& group, const std::string& sub_verb) {
  const Verb* verb = FindVerb(group);
  const SubVerb* sub = verb != nullptr ? FindSubVerb(*verb, sub_verb) : nullptr;
  return "usage: ddslam " + group + " " + sub_verb + (sub != nullptr ? " " + sub->arguments : "");
}

void PrintSubVerbUsage(const Verb& verb, const SubVerb& sub_verb) {
  std::cout << UsageLine(verb.name, sub_verb.name) << "\n";
  if (!sub_verb.description.empty()) std::cout << "\n" << sub_verb.description << "\n";
  if (!verb.footer.empty()) std::cout << "\n" << verb.footer;
}

int Dispatch(int argc, char** argv) {
  if (argc < 2 || IsHelp(argv[1])) {
    PrintUsage();
    return argc < 2 ? kExitConfig : kExitOk;
  }
  if (std::strcmp(argv[1], "--verbs") == 0) {
    for (const Verb& v : Verbs()) {
      std::cout << v.name << "\n";
      for (const SubVerb& s : v.sub_verbs) std::cout << v.name << " " << s.name << "\n";
    }
    return kExitOk;
  }
  const Verb* verb = FindVerb(argv[1]);
  if (verb == nullptr) {
    std::cerr << "ddslam: unknown verb '" << argv[1] << "' (see ddslam --help)\n";
    return kExitConfig;
  }
  if (!verb->sub_verbs.empty()) {
    if (argc == 2 || IsHelp(argv[2])) {
      PrintGroupUsage(*verb);
      return argc == 2 ? kExitConfig : kExitOk;
    }
    const SubVerb* sub_verb = FindSubVerb(*verb, argv[2]);
    if (sub_verb == nullptr) {
      std::cerr << "ddslam " << verb->name << ": unknown verb '" << argv[2] << "' (see ddslam " << verb->name
                << " --help)\n";
      return kExitConfig;
    }
    if (!sub_verb->prints_own_help) {
      for (int i = 3; i < argc; ++i) {
        if (IsHelp(argv[i])) {
          PrintSubVerbUsage(*verb, *sub_verb);
          return kExitOk;
        }
      }
    }
  }
  // -h is --help to every verb.
  std::vector<char*> args(argv + 1, argv + argc);
  static char help[] = "--help";
  for (char*& arg : args)
    if (IsHelp(arg)) arg = help;
  args.push_back(nullptr);
  return verb->main(argc - 1, args.data());
}

}  // namespace ddslam::cli
