// Launch graphs: substitution, --set forwarding, start order, and every kind of bad graph rejected
// before anything starts, with the file, line and key in the message.
#include "launcher/graph.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>

namespace ddslam::launcher {
namespace {

class Graph : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "ddslam_graph_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    std::ofstream(dir_ + "/a.yaml") << "a: {}\n";
    context_.bin_dir = "/bin";
    context_.root_dir = dir_;
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }
  std::string Write(const std::string& text) {
    const std::string path = dir_ + "/graph.yaml";
    std::ofstream(path) << text;
    return path;
  }
  std::string ErrorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
      LoadGraph(Write(text), overrides, context_);
    } catch (const GraphError& e) {
      return e.what();
    }
    return "no error";
  }
  std::string dir_;
  GraphContext context_;
};

TEST_F(Graph, SubstitutesArgumentsForwardsSetsAndOrdersByRequires) {
  const std::string path = Write(
      "name: test\narguments:\n  tool: \"true\"\n  word: hello\nenv:\n  GREETING: $(word)\nprocesses:\n"
      "  - name: second\n    executable: $(tool)\n    requires: [first]\n    config: [a.yaml]\n"
      "  - name: first\n    executable: \"false\"\n    args: [$(word), x$(word)y]\n    required: false\n"
      "    respawn: true\n    respawn_limit: 2\n    reads: [other]\n");
  const LaunchGraph g = LoadGraph(path, {"word=bye", "other.key=1", "dds.vendor=fastdds"}, context_);
  ASSERT_EQ(g.processes.size(), 2u);
  EXPECT_EQ(g.processes[0].name, "first");  // required by "second", so started before it
  EXPECT_EQ(g.processes[0].executable, "/bin/false");
  EXPECT_EQ(g.processes[0].args, (std::vector<std::string>{"bye", "xbyey"}));
  EXPECT_EQ(g.processes[0].sets, (std::vector<std::string>{"other.key=1", "dds.vendor=fastdds"}));
  EXPECT_FALSE(g.processes[0].required);
  EXPECT_TRUE(g.processes[0].respawn);
  EXPECT_EQ(g.processes[0].respawn_limit, 2);
  EXPECT_EQ(g.processes[1].sets, (std::vector<std::string>{"dds.vendor=fastdds"}));
  EXPECT_EQ(g.processes[1].config_files, (std::vector<std::string>{dir_ + "/a.yaml"}));
  EXPECT_EQ(g.processes[1].env.at("GREETING"), "bye");
  EXPECT_EQ(CommandLine(g.processes[1]),
            (std::vector<std::string>{"/bin/true", "--config", dir_ + "/a.yaml", "--set", "dds.vendor=fastdds"}));
}

TEST_F(Graph, RespawnSetsJoinTheCommandLineOnlyWhenRestartedWithSubstitutedKeys) {
  const std::string path = Write(
      "name: test\narguments:\n  backend: tinyslam\n  dir: /var/state\nprocesses:\n"
      "  - name: slam\n    executable: \"true\"\n    respawn: true\n    set:\n      $(backend).checkpoint.dir: $(dir)\n"
      "    respawn_set:\n      $(backend).resume.from: $(dir)\n");
  const LaunchGraph g = LoadGraph(path, {"dir=/srv"}, context_);
  ASSERT_EQ(g.processes.size(), 1u);
  EXPECT_EQ(CommandLine(g.processes[0]),
            (std::vector<std::string>{"/bin/true", "--set", "tinyslam.checkpoint.dir=/srv"}));
  EXPECT_EQ(CommandLine(g.processes[0], true),
            (std::vector<std::string>{"/bin/true", "--set", "tinyslam.checkpoint.dir=/srv", "--set",
                                      "tinyslam.resume.from=/srv"}));
  EXPECT_NE(ErrorOf("processes:\n  - name: x\n    executable: \"true\"\n    respawn_set: [a]\n")
                .find("processes.x.respawn_set: expected a mapping of key: value"),
            std::string::npos);
}

// `if: false` leaves a process out before its executable is looked for (a build without the camera
// parts has no aruco), and whoever requires it starts without it; anything but true/false is an error.
TEST_F(Graph, AnIfConditionLeavesAProcessOutBeforeItsExecutableIsLookedFor) {
  const std::string text =
      "name: test\narguments:\n  camera: \"true\"\nprocesses:\n"
      "  - name: detector\n    if: $(camera)\n    executable: no_such_program_anywhere\n"
      "  - name: slam\n    executable: \"true\"\n    requires: [detector]\n";
  const LaunchGraph off = LoadGraph(Write(text), {"camera=false"}, context_);
  ASSERT_EQ(off.processes.size(), 1u);
  EXPECT_EQ(off.processes[0].name, "slam");
  EXPECT_TRUE(off.processes[0].requires_processes.empty());
  EXPECT_NE(ErrorOf(text).find("processes.detector.executable: 'no_such_program_anywhere' is not an executable"),
            std::string::npos);
  EXPECT_NE(ErrorOf(text, {"camera=maybe"}).find("processes.detector.if: expected true or false, got 'maybe'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("name: t\nprocesses:\n  - name: a\n    if: false\n    executable: \"true\"\n")
                .find("every process is left out"),
            std::string::npos);
}

TEST_F(Graph, BadGraphsAreRejectedWithFileLineAndKey) {
  const std::string path = dir_ + "/graph.yaml";
  EXPECT_NE(ErrorOf("processes:\n  - name: x\n    executable: \"true\"\n    respwan: true\n")
                .find(path + ":4: processes.x.respwan: unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf("processes:\n  - name: x\n    executable: no-such-program-here\n")
                .find("processes.x.executable: 'no-such-program-here' is not an executable"),
            std::string::npos);
  EXPECT_NE(ErrorOf("processes:\n  - name: x\n    executable: \"true\"\n    requires: [y]\n")
                .find("processes.x.requires: unknown process 'y'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("processes:\n  - name: x\n    executable: \"true\"\n    requires: [y]\n"
                    "  - name: y\n    executable: \"true\"\n    requires: [x]\n")
                .find("processes require each other in a cycle: x -> y -> x"),
            std::string::npos);
  EXPECT_NE(ErrorOf("processes:\n  - name: x\n    executable: \"true\"\n  - name: x\n    executable: \"true\"\n")
                .find("a second process with this name"),
            std::string::npos);
  EXPECT_NE(ErrorOf("processes:\n  - name: x\n    executable: \"true\"\n    args: [$(nope)]\n")
                .find("$(nope) is not a graph argument"),
            std::string::npos);
  EXPECT_NE(ErrorOf("processes:\n  - name: x\n    executable: \"true\"\n", {"tinyslam.map.resolution_m=2"})
                .find("--set tinyslam.map.resolution_m=2: neither a graph argument nor read by any process"),
            std::string::npos);
  EXPECT_NE(ErrorOf("processes:\n  - name: x\n    executable: \"true\"\n    config: [missing.yaml]\n")
                .find("cannot read missing.yaml"),
            std::string::npos);
  EXPECT_NE(ErrorOf("processes: [\n").find("invalid YAML"), std::string::npos);
  EXPECT_NE(ErrorOf("name: nothing\n").find("expected a non-empty list of processes"), std::string::npos);
  EXPECT_NE(ErrorOf("processes:\n  - name: x\n    executable: \"true\"\n    respawn_limit: -1\n")
                .find("processes.x.respawn_limit: must be in"),
            std::string::npos);
}

TEST_F(Graph, TheBundledGraphsLoad) {
  GraphContext context{DDSLAM_BIN_DIR_FOR_TESTS, DDSLAM_SOURCE_DIR_FOR_TESTS};
  const auto slam_of = [](const LaunchGraph& g) {
    return *std::find_if(g.processes.begin(), g.processes.end(), [](const ProcessSpec& p) { return p.name == "slam"; });
  };
  for (const char* graph : {"bringup/replay.yaml", "bringup/robot.yaml", "bringup/turtlebot3.yaml"}) {
    SCOPED_TRACE(graph);
    const LaunchGraph g = LoadGraph(std::string(DDSLAM_SOURCE_DIR_FOR_TESTS) + "/" + graph, {}, context);
    EXPECT_GE(g.processes.size(), 3u);
    EXPECT_NE(slam_of(g).executable.find("/tinyslam"), std::string::npos);
  }
  // The camera robot maps its markers with fastslam by default.
  const LaunchGraph camera =
      LoadGraph(std::string(DDSLAM_SOURCE_DIR_FOR_TESTS) + "/bringup/robot_camera.yaml", {}, context);
  EXPECT_NE(slam_of(camera).executable.find("/fastslam"), std::string::npos);
  EXPECT_TRUE(std::any_of(camera.processes.begin(), camera.processes.end(),
                          [](const ProcessSpec& p) { return p.executable.find("/aruco") != std::string::npos; }));
  // The backend is one key.
  const LaunchGraph fast =
      LoadGraph(std::string(DDSLAM_SOURCE_DIR_FOR_TESTS) + "/bringup/robot.yaml", {"slam.backend=fastslam"}, context);
  EXPECT_NE(slam_of(fast).executable.find("/fastslam"), std::string::npos);
  EXPECT_NE(slam_of(fast).config_files.back().find("config/fastslam.yaml"), std::string::npos);
  EXPECT_THROW(
      LoadGraph(std::string(DDSLAM_SOURCE_DIR_FOR_TESTS) + "/bringup/robot.yaml", {"slam.backend=gmapping"}, context),
      GraphError);
}

}  // namespace
}  // namespace ddslam::launcher
