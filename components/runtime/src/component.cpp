// The process skeleton (see component.hpp).
#include "runtime/component.hpp"

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "common/key_loader.hpp"
#include "common/log.hpp"
#include "runtime/node_runner.hpp"
#include "transport/topic_names.hpp"

namespace ddslam {
namespace {

constexpr const char* kEnvVendor = "DDSLAM_DDS_VENDOR";
constexpr const char* kEnvDomain = "DDSLAM_DOMAIN_ID";
constexpr const char* kEnvDiscovery = "DDSLAM_DDS_DISCOVERY";
constexpr const char* kEnvNamespace = "DDSLAM_NAMESPACE";

void PrintUsage(const std::string& name, const std::string& summary, const std::string& usage_arguments) {
  std::cout << "usage: " << name << (usage_arguments.empty() ? "" : " " + usage_arguments)
            << " [--config FILE]... [--set key=value]... [--log-level debug|info|warn|error]\n\n"
            << summary << "\n\n"
            << "  --config FILE     add a YAML configuration layer (later layers win)\n"
            << "  --set key=value   override one key, e.g. --set dds.vendor=fastdds\n"
            << "  --log-level L     debug, info, warn or error (default info)\n"
            << "  --check-config    load and check the configuration, then exit (0 ok, 2 an error); starts nothing\n"
            << "Environment: " << kEnvVendor << ", " << kEnvDomain << ", " << kEnvDiscovery << ", " << kEnvNamespace
            << " override dds.vendor, dds.domain_id, dds.discovery, dds.namespace; below them ROS 2's ROS_DOMAIN_ID,\n"
            << "ROS_LOCALHOST_ONLY and ROS_AUTOMATIC_DISCOVERY_RANGE; --set wins over all.\n";
}

// Blocks SIGINT and SIGTERM in this thread and every thread created after (DDS threads included).
sigset_t BlockStopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  return set;
}

}  // namespace

keys::TextKind TopicKind() {
  return {"topic", [](const std::string& topic) -> std::optional<std::string> {
            try {
              transport::ResolveTopicName("", topic);
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
            return std::nullopt;
          }};
}

keys::TextKind OptionalFrameKind() {
  return {"frame", [](const std::string& frame) -> std::optional<std::string> {
            if (frame.empty()) return std::nullopt;
            return FrameKind().check(frame);
          }};
}

keys::TextKind NamespaceKind() {
  return {"namespace", [](const std::string& ros_namespace) -> std::optional<std::string> {
            try {
              transport::NormalizeNamespace(ros_namespace);
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
            return std::nullopt;
          }};
}

keys::TextKind FrameKind() {
  return {"frame", [](const std::string& frame) -> std::optional<std::string> {
            if (frame.empty() || frame[0] == '/') return std::string("a frame id, not empty, no leading '/'");
            return std::nullopt;
          }};
}

namespace {

// dds.topic_qos: topic -> profile word, each topic a valid name.
void ReadTopicQos(transport::TransportConfig& config, const keys::Reader& reader, const std::string& key) {
  std::map<std::string, std::string> words;
  reader.Read(key, words);
  const std::vector<std::pair<std::string, transport::QosProfile>> profiles = {
      {"sensor", transport::QosProfile::kSensor},
      {"lossless", transport::QosProfile::kLossless},
      {"latched", transport::QosProfile::kLatched},
      {"state", transport::QosProfile::kState}};
  for (const auto& [topic, word] : words) {
    if (auto why = TopicKind().check(topic)) reader.Fail(key + "." + topic, *why);
    const std::pair<std::string, transport::QosProfile>* profile = nullptr;
    for (const auto& p : profiles) {
      if (p.first == word) profile = &p;
    }
    if (profile == nullptr) {
      reader.Fail(key + "." + topic, "expected one of sensor, lossless, latched, state, got '" + word + "'");
    }
    config.topic_qos[topic] = profile->second;
  }
}

std::string ShowTopicQos(const transport::TransportConfig& config) {
  std::string text;
  for (const auto& [topic, profile] : config.topic_qos) {
    text += (text.empty() ? "" : ", ") + topic + ": " + std::string(transport::ToString(profile));
  }
  return "{" + text + "}";
}

}  // namespace

const keys::KeySet<transport::TransportConfig>& TransportKeys() {
  using T = transport::TransportConfig;
  using S = transport::SecurityConfig;
  static const auto security =
      keys::KeySet<S>()
          .Flag("enabled", &S::enabled, "DDS Security (docs/security.md): authenticated, access-controlled, encrypted.")
          .Text("keystore", &S::keystore, "The keystore directory (`ddslam security create-keystore DIR`).")
          .Text("enclave", &S::enclave,
                "The enclave whose certificate and permissions this process uses (default /ddslam/<executable>; "
                "in a namespace, /<namespace>/ddslam/<executable>).")
          .Require("keystore", "dds.security.enabled needs a keystore (`ddslam security create-keystore DIR`)",
                   [](const S& s) { return !s.enabled || !s.keystore.empty(); });
  static const auto keys =
      keys::KeySet<T>()
          .Choice("vendor", &T::vendor,
                  {{"cyclonedds", transport::Vendor::kCycloneDds}, {"fastdds", transport::Vendor::kFastDds}},
                  "The DDS implementation.")
          .Number("domain_id", &T::domain_id, keys::Range::Closed(0, transport::kMaxDomainId), "", "The DDS domain.")
          .Text("namespace", &T::ros_namespace,
                "The process's ROS namespace (docs/multi_robot.md): `robot2` puts its relative topics under "
                "/robot2/ (/robot2/scan, /robot2/tf) and prefixes its tf frames (robot2/map); \"\": the root.",
                NamespaceKind())
          .Choice("discovery", &T::discovery,
                  {{"localhost", transport::Discovery::kLocalhost}, {"lan", transport::Discovery::kLan}},
                  "lan: multicast, each vendor's out-of-the-box discovery (ROS 2's default); localhost: loopback only.")
          .Custom({"topic_qos", "map", "", "", "topic: sensor | lossless | latched | state",
                   "Per-topic QoS profile in this process, e.g. `dds.topic_qos./scan: lossless`."},
                  ReadTopicQos, ShowTopicQos)
          .Section("security", &T::security, security);
  return keys;
}

transport::TransportConfig LoadTransportConfig(const ConfigTree& tree, const std::string& process_name) {
  transport::TransportConfig config;
  const SectionReader reader(tree, "dds");
  TransportKeys().Read(config, reader);
  config.ros_namespace = transport::NormalizeNamespace(config.ros_namespace);
  // One enclave per executable: its name, the log name's first word (the CLI's verbs, logged as
  // "ddslam topic echo", are all /ddslam/ddslam), under the process's namespace.
  if (!tree.Has("dds.security.enclave")) {
    config.security.enclave = config.ros_namespace + "/ddslam/" + process_name.substr(0, process_name.find(' '));
  }
  if (config.security.enabled) {
    try {
      transport::EnclaveDirectory(config.security.keystore, config.security.enclave);
    } catch (const std::invalid_argument& e) {
      reader.Fail("security.enclave", e.what());
    }
    try {
      transport::LocateEnclave(config.security);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(tree.SourceOf("dds.security.enabled") + ": dds.security: " + e.what());
    }
  }
  return config;
}

void ApplyEnvironment(ConfigTree& tree, const EnvLookup& getenv) {
  const auto set = [&tree](const char* variable, const std::string& key, const std::string& value) {
    tree.Set(key + "=" + value, std::string("env ") + variable);
  };
  if (const char* v = getenv("ROS_DOMAIN_ID"); v != nullptr && *v != '\0') set("ROS_DOMAIN_ID", "dds.domain_id", v);
  if (const char* v = getenv("ROS_AUTOMATIC_DISCOVERY_RANGE"); v != nullptr && *v != '\0') {
    const std::string range = v;
    if (range == "LOCALHOST") {
      set("ROS_AUTOMATIC_DISCOVERY_RANGE", "dds.discovery", "localhost");
    } else if (range == "SUBNET" || range == "SYSTEM_DEFAULT") {
      set("ROS_AUTOMATIC_DISCOVERY_RANGE", "dds.discovery", "lan");
    } else {
      throw ConfigError("env ROS_AUTOMATIC_DISCOVERY_RANGE: '" + range +
                        "' is not supported (LOCALHOST, SUBNET or SYSTEM_DEFAULT; OFF has no ddslam profile)");
    }
  } else if (const char* only = getenv("ROS_LOCALHOST_ONLY"); only != nullptr && *only != '\0') {
    const std::string value = only;
    if (value != "0" && value != "1") throw ConfigError("env ROS_LOCALHOST_ONLY: expected 0 or 1, got '" + value + "'");
    set("ROS_LOCALHOST_ONLY", "dds.discovery", value == "1" ? "localhost" : "lan");
  }
  // SROS2's variables: the keystore and enclave a secured ROS 2 process uses.
  if (const char* v = getenv("ROS_SECURITY_ENABLE"); v != nullptr && *v != '\0') {
    const std::string value = v;
    if (value != "true" && value != "false") {
      throw ConfigError("env ROS_SECURITY_ENABLE: expected true or false, got '" + value + "'");
    }
    set("ROS_SECURITY_ENABLE", "dds.security.enabled", value);
  }
  if (const char* v = getenv("ROS_SECURITY_KEYSTORE"); v != nullptr && *v != '\0') {
    set("ROS_SECURITY_KEYSTORE", "dds.security.keystore", v);
  }
  if (const char* v = getenv("ROS_SECURITY_ENCLAVE_OVERRIDE"); v != nullptr && *v != '\0') {
    set("ROS_SECURITY_ENCLAVE_OVERRIDE", "dds.security.enclave", v);
  }
  if (const char* v = getenv("ROS_SECURITY_STRATEGY"); v != nullptr && *v != '\0' && std::string(v) != "Enforce") {
    throw ConfigError(std::string("env ROS_SECURITY_STRATEGY: '") + v +
                      "' is not supported: with security enabled ddslam always enforces (a missing or bad "
                      "enclave stops the process); use Enforce or unset it");
  }
  if (const char* v = getenv(kEnvVendor)) set(kEnvVendor, "dds.vendor", v);
  if (const char* v = getenv(kEnvDomain)) set(kEnvDomain, "dds.domain_id", v);
  if (const char* v = getenv(kEnvDiscovery)) set(kEnvDiscovery, "dds.discovery", v);
  if (const char* v = getenv(kEnvNamespace)) set(kEnvNamespace, "dds.namespace", v);
}

void ComponentContext::OnStop(std::function<void()> callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stop_requested_) {
    callback();
    return;
  }
  on_stop_.push_back(std::move(callback));
}

bool ComponentContext::stop_requested() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stop_requested_;
}

void ComponentContext::RequestStop() {
  std::lock_guard<std::mutex> lock(mutex_);
  stop_requested_ = true;
  for (auto& callback : on_stop_) callback();
}

int ComponentRunner::Run(int argc, char** argv, const std::string& name, const std::string& summary,
                         const std::string& usage_arguments, const Loader& load, const Runner& run) {
  const sigset_t stop_signals = BlockStopSignals();
  SetLogComponent(name);
  ComponentContext context;
  context.name_ = name;

  try {
    ConfigTree tree;
    std::vector<std::string> sets;
    bool check_only = false;
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      const auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw ConfigError(arg + " needs a value (see --help)");
        return argv[++i];
      };
      if (arg == "--help" || arg == "-h") {
        PrintUsage(name, summary, usage_arguments);
        return kExitOk;
      } else if (arg == "--check-config") {
        check_only = true;
      } else if (arg == "--config") {
        tree.LoadFile(value());
      } else if (arg == "--set") {
        sets.push_back(value());
      } else if (arg == "--log-level") {
        const std::string level = value();
        const auto parsed = ParseLogLevel(level);
        if (!parsed) throw ConfigError("--log-level: expected debug, info, warn or error, got '" + level + "'");
        SetLogLevel(*parsed);
      } else if (arg.rfind("--", 0) == 0) {
        throw ConfigError("unknown option '" + arg + "' (see --help)");
      } else {
        context.arguments_.push_back(arg);
      }
    }
    if (!usage_arguments.empty() && context.arguments_.empty()) {
      throw ConfigError("missing " + usage_arguments + " (see --help)");
    }
    if (usage_arguments.empty() && !context.arguments_.empty()) {
      throw ConfigError("unexpected argument '" + context.arguments_.front() + "' (see --help)");
    }
    ApplyEnvironment(tree, [](const char* variable) { return std::getenv(variable); });
    for (const auto& s : sets) tree.Set(s);

    context.transport_ = LoadTransportConfig(tree, name);
    load(tree);
    tree.RejectUnknown();
    if (check_only) {
      std::cout << name << ": configuration ok\n";
      return kExitOk;
    }
  } catch (const ConfigError& e) {
    std::cerr << name << ": configuration error: " << e.what() << "\n";
    return kExitConfig;
  }

  // The signal thread: the only place SIGINT/SIGTERM are received.
  std::atomic<bool> exiting{false};
  std::thread signal_thread([&context, &exiting, stop_signals] {
    int signal_number = 0;
    while (sigwait(&stop_signals, &signal_number) == 0) {
      if (exiting.load()) return;  // the wake-up sent at shutdown
      if (context.stop_requested()) {
        LogWarn("second stop signal: exiting now");
        std::_Exit(128 + signal_number);
      }
      LogInfo("stop requested (signal ", signal_number, ")");
      context.RequestStop();
    }
  });

  int code = kExitFailure;
  try {
    code = run(context);
  } catch (const ConfigError& e) {
    LogError("configuration error: ", e.what());
    code = kExitConfig;
  } catch (const InputError& e) {
    LogError(e.what());
    code = kExitBadInput;
  } catch (const std::exception& e) {
    LogError(e.what());
    code = kExitFailure;
  }

  // Wake the signal thread so that it ends.
  {
    std::lock_guard<std::mutex> lock(context.mutex_);
    context.on_stop_.clear();
  }
  exiting.store(true);
  pthread_kill(signal_thread.native_handle(), SIGTERM);
  signal_thread.join();
  return code;
}

}  // namespace ddslam
