// Launch graph loading and checks (see graph.hpp).
#include "launcher/graph.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <set>
#include <sstream>

namespace ddslam::launcher {
namespace {

// Error prefix "FILE:LINE: key".
std::string Where(const std::string& file, const YAML::Node& node, const std::string& key) {
  return file + ":" + std::to_string(node.Mark().line + 1) + ": " + key;
}

[[noreturn]] void Fail(const std::string& where, const std::string& why) { throw GraphError(where + ": " + why); }

void CheckKeys(const std::string& file, const YAML::Node& map, const std::string& what,
               const std::set<std::string>& known) {
  if (!map.IsMap()) Fail(Where(file, map, what), "expected a mapping");
  for (const auto& entry : map) {
    if (!entry.first.IsScalar()) Fail(Where(file, entry.first, what), "a key must be a plain name");
    const std::string key = entry.first.as<std::string>();
    if (known.count(key) == 0) Fail(Where(file, entry.first, what + "." + key), "unknown key");
  }
}

// Replaces every $(name) by its argument; an unknown name is an error.
std::string Substitute(const std::string& text, const std::map<std::string, std::string>& arguments,
                       const std::string& where) {
  std::string out;
  size_t at = 0;
  while (true) {
    const size_t open = text.find("$(", at);
    if (open == std::string::npos) break;
    const size_t close = text.find(')', open);
    if (close == std::string::npos) Fail(where, "unterminated $( in '" + text + "'");
    const std::string name = text.substr(open + 2, close - open - 2);
    const auto it = arguments.find(name);
    if (it == arguments.end()) Fail(where, "$(" + name + ") is not a graph argument");
    out += text.substr(at, open - at) + it->second;
    at = close + 1;
  }
  return out + text.substr(at);
}

std::string Text(const std::string& file, const YAML::Node& node, const std::string& key,
                 const std::map<std::string, std::string>& arguments) {
  if (!node.IsScalar()) Fail(Where(file, node, key), "expected a string");
  return Substitute(node.as<std::string>(), arguments, Where(file, node, key));
}

std::vector<std::string> TextList(const std::string& file, const YAML::Node& node, const std::string& key,
                                  const std::map<std::string, std::string>& arguments) {
  std::vector<std::string> out;
  if (!node) return out;
  if (!node.IsSequence()) Fail(Where(file, node, key), "expected a list");
  for (const auto& item : node) out.push_back(Text(file, item, key, arguments));
  return out;
}

bool Boolean(const std::string& file, const YAML::Node& node, const std::string& key, bool fallback) {
  if (!node) return fallback;
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    Fail(Where(file, node, key), "expected true or false");
  }
}

// `if:` after $(argument) substitution: "true" or "false" (ROS 2 launch's `if` condition).
bool Condition(const std::string& file, const YAML::Node& node, const std::string& key,
               const std::map<std::string, std::string>& arguments) {
  if (!node) return true;
  const std::string value = Text(file, node, key, arguments);
  if (value != "true" && value != "false") Fail(Where(file, node, key), "expected true or false, got '" + value + "'");
  return value == "true";
}

double Number(const std::string& file, const YAML::Node& node, const std::string& key, double fallback, double low,
              double high) {
  if (!node) return fallback;
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(Where(file, node, key), "expected a number");
  }
  if (!(v >= low && v <= high))
    Fail(Where(file, node, key), "must be in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
  return v;
}

std::string ResolveExecutable(const std::string& name, const GraphContext& context) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  std::vector<std::string> dirs{context.bin_dir};
  if (const char* path = std::getenv("PATH")) {
    std::stringstream s(path);
    for (std::string dir; std::getline(s, dir, ':');) dirs.push_back(dir);
  }
  for (const std::string& dir : dirs) {
    const std::string candidate = dir + "/" + name;
    if (!dir.empty() && access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

std::string GraphDirectory(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

// Start order: each process after those it requires; a cycle is an error.
std::vector<ProcessSpec> Ordered(const std::vector<ProcessSpec>& processes, const std::string& file) {
  std::map<std::string, const ProcessSpec*> by_name;
  for (const auto& p : processes) by_name[p.name] = &p;
  std::vector<ProcessSpec> ordered;
  std::map<std::string, int> state;  // 1 visiting, 2 done
  std::function<void(const ProcessSpec&, std::vector<std::string>&)> visit = [&](const ProcessSpec& p,
                                                                                 std::vector<std::string>& chain) {
    if (state[p.name] == 2) return;
    chain.push_back(p.name);
    if (state[p.name] == 1) {
      std::string cycle;
      for (const auto& n : chain) cycle += (cycle.empty() ? "" : " -> ") + n;
      Fail(file, "processes require each other in a cycle: " + cycle);
    }
    state[p.name] = 1;
    for (const auto& r : p.requires_processes) visit(*by_name.at(r), chain);
    state[p.name] = 2;
    chain.pop_back();
    ordered.push_back(p);
  };
  for (const auto& p : processes) {
    std::vector<std::string> chain;
    visit(p, chain);
  }
  return ordered;
}

}  // namespace

// LoadGraph without its last line of defence (see there).
static LaunchGraph ReadGraph(const std::string& path, const std::vector<std::string>& overrides,
                             const GraphContext& context) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw GraphError(path + ": cannot open the launch graph");
  } catch (const YAML::ParserException& e) {
    throw GraphError(path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  CheckKeys(path, root, "graph", {"name", "arguments", "env", "sigint_timeout_s", "sigterm_timeout_s", "processes"});
  LaunchGraph graph;
  graph.path = path;
  graph.name = root["name"] ? root["name"].as<std::string>() : path;
  if (root["arguments"] && !root["arguments"].IsMap()) {
    Fail(Where(path, root["arguments"], "arguments"), "expected a mapping of name: default");
  }
  for (const auto& entry : root["arguments"]) {
    graph.arguments[entry.first.as<std::string>()] = entry.second.IsNull() ? "" : entry.second.as<std::string>();
  }
  // Overrides: graph arguments first, the rest forwarded to the processes that read them.
  std::vector<std::pair<std::string, std::string>> forwarded;
  for (const std::string& o : overrides) {
    const size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0) throw GraphError("--set " + o + ": expected key=value");
    const std::string key = o.substr(0, eq);
    if (graph.arguments.count(key) != 0) {
      graph.arguments[key] = o.substr(eq + 1);
    } else {
      forwarded.emplace_back(key, o);
    }
  }
  graph.sigint_timeout_s = Number(path, root["sigint_timeout_s"], "sigint_timeout_s", 5.0, 0.1, 600);
  graph.sigterm_timeout_s = Number(path, root["sigterm_timeout_s"], "sigterm_timeout_s", 2.0, 0.1, 600);
  std::map<std::string, std::string> graph_env;
  if (root["env"]) {
    if (!root["env"].IsMap()) Fail(Where(path, root["env"], "env"), "expected a mapping");
    for (const auto& e : root["env"])
      graph_env[e.first.as<std::string>()] = Text(path, e.second, "env", graph.arguments);
  }
  const YAML::Node processes = root["processes"];
  if (!processes || !processes.IsSequence() || processes.size() == 0) {
    Fail(path + ": processes", "expected a non-empty list of processes");
  }
  std::vector<ProcessSpec> specs;
  std::set<std::string> names, left_out;
  for (const auto& node : processes) {
    if (!node.IsMap()) Fail(Where(path, node, "processes"), "expected a mapping per process");
    ProcessSpec p;
    if (!node["name"]) Fail(Where(path, node, "processes"), "name: missing");
    p.name = Text(path, node["name"], "name", graph.arguments);
    const std::string key = "processes." + p.name;
    CheckKeys(path, node, key,
              {"name", "if", "executable", "args", "config", "set", "env", "required", "respawn", "respawn_limit",
               "respawn_backoff_s", "respawn_set", "requires", "reads"});
    if (!names.insert(p.name).second) Fail(Where(path, node["name"], key), "a second process with this name");
    // `if: false` leaves the process out before its executable is looked for (a build without it).
    if (!Condition(path, node["if"], key + ".if", graph.arguments)) {
      left_out.insert(p.name);
      continue;
    }
    if (!node["executable"]) Fail(Where(path, node, key), "executable: missing");
    const std::string executable = Text(path, node["executable"], key + ".executable", graph.arguments);
    p.executable = ResolveExecutable(executable, context);
    if (p.executable.empty()) {
      Fail(Where(path, node["executable"], key + ".executable"),
           "'" + executable + "' is not an executable in " + context.bin_dir +
               " or on PATH (not built? tools/setup.sh --processes builds every process)");
    }
    p.args = TextList(path, node["args"], key + ".args", graph.arguments);
    for (const std::string& file : TextList(path, node["config"], key + ".config", graph.arguments)) {
      // Relative to the graph's directory, else to the repository root.
      std::string resolved = file;
      if (!file.empty() && file.front() != '/') {
        resolved = GraphDirectory(path) + "/" + file;
        if (access(resolved.c_str(), R_OK) != 0) resolved = context.root_dir + "/" + file;
      }
      if (access(resolved.c_str(), R_OK) != 0) {
        Fail(Where(path, node["config"], key + ".config"),
             "cannot read " + file + " (from the graph's directory or " + context.root_dir + ")");
      }
      p.config_files.push_back(resolved);
    }
    // Keys and values of `set` and `respawn_set` take $(argument) substitutions.
    const auto assignments = [&](const char* field, std::vector<std::string>& out) {
      const YAML::Node map = node[field];
      if (!map) return;
      if (!map.IsMap()) Fail(Where(path, map, key + "." + field), "expected a mapping of key: value");
      for (const auto& s : map) {
        out.push_back(Text(path, s.first, key + "." + field, graph.arguments) + "=" +
                      Text(path, s.second, key + "." + field, graph.arguments));
      }
    };
    assignments("set", p.sets);
    assignments("respawn_set", p.respawn_sets);
    p.env = graph_env;
    if (node["env"]) {
      if (!node["env"].IsMap()) Fail(Where(path, node["env"], key + ".env"), "expected a mapping");
      for (const auto& e : node["env"])
        p.env[e.first.as<std::string>()] = Text(path, e.second, key + ".env", graph.arguments);
    }
    p.required = Boolean(path, node["required"], key + ".required", true);
    p.respawn = Boolean(path, node["respawn"], key + ".respawn", false);
    p.respawn_limit = static_cast<int>(Number(path, node["respawn_limit"], key + ".respawn_limit", 3, 0, 1000));
    p.respawn_backoff_s = Number(path, node["respawn_backoff_s"], key + ".respawn_backoff_s", 0.5, 0.0, 600);
    p.requires_processes = TextList(path, node["requires"], key + ".requires", graph.arguments);
    // `reads`: the config sections the process reads (default: its executable's name), for --set forwarding.
    std::vector<std::string> reads = TextList(path, node["reads"], key + ".reads", graph.arguments);
    if (reads.empty()) reads.push_back(executable.substr(executable.find_last_of('/') + 1));
    for (const auto& [set_key, assignment] : forwarded) {
      const std::string section = set_key.substr(0, set_key.find('.'));
      const bool mine =
          section == "dds" || section == p.name || std::find(reads.begin(), reads.end(), section) != reads.end();
      if (mine) p.sets.push_back(assignment);
    }
    specs.push_back(std::move(p));
  }
  for (const auto& [set_key, assignment] : forwarded) {
    const std::string section = set_key.substr(0, set_key.find('.'));
    bool read = section == "dds";
    for (const auto& p : specs) {
      for (const auto& s : p.sets) read = read || s == assignment;
    }
    if (!read)
      throw GraphError("--set " + assignment + ": neither a graph argument nor read by any process of " + path);
  }
  for (auto& p : specs) {
    for (const auto& r : p.requires_processes) {
      if (names.count(r) == 0) Fail(path + ": processes." + p.name + ".requires", "unknown process '" + r + "'");
    }
    // A process left out (`if: false`) is not there to start first.
    auto& required = p.requires_processes;
    required.erase(
        std::remove_if(required.begin(), required.end(), [&](const auto& r) { return left_out.count(r) > 0; }),
        required.end());
  }
  if (specs.empty()) Fail(path + ": processes", "every process is left out by its `if:`");
  graph.processes = Ordered(specs, path);
  return graph;
}

LaunchGraph LoadGraph(const std::string& path, const std::vector<std::string>& overrides, const GraphContext& context) {
  try {
    return ReadGraph(path, overrides, context);
  } catch (const YAML::Exception& e) {
    // A node of another kind where the reader wanted a scalar (a list as an argument's value, ...).
    throw GraphError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

std::vector<std::string> CommandLine(const ProcessSpec& process, bool respawn) {
  std::vector<std::string> argv{process.executable};
  argv.insert(argv.end(), process.args.begin(), process.args.end());
  for (const auto& c : process.config_files) {
    argv.push_back("--config");
    argv.push_back(c);
  }
  for (const auto& s : process.sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  if (respawn) {
    for (const auto& s : process.respawn_sets) {
      argv.push_back("--set");
      argv.push_back(s);
    }
  }
  return argv;
}

}  // namespace ddslam::launcher
