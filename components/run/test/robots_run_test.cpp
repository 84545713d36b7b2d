// The robots of a multi-robot run: the list given, and each robot's own run's command line.
#include "run/robots_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace ddslam::run {
namespace {

TEST(Robots, RangesAndListsGiveEachRobotOnceAscending) {
  EXPECT_EQ(ParseRobots("1-5"), (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(ParseRobots("3,1,5"), (std::vector<int>{1, 3, 5}));
  EXPECT_EQ(ParseRobots("2-3,5,3"), (std::vector<int>{2, 3, 5}));
  EXPECT_EQ(ParseRobots("4"), (std::vector<int>{4}));
  for (const char* bad : {"", "0", "1-", "a", "5-1", "1,,2", "-2"}) {
    EXPECT_THROW(ParseRobots(bad), std::invalid_argument) << bad;
  }
  try {
    ParseRobots("1-x");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "--robots 1-x: 'x' is not a robot number (1 or more)");
  }
}

TEST(Robots, EachRobotRunsAloneInItsNamespaceOnTheSharedDomainWithTheRunsOptions) {
  RunOptions o;
  o.dataset = "/data/Dataset6";
  o.backend = "fastslam";
  o.out_dir = "/out";
  o.skip_bad_lines = true;
  o.sets = {"fastslam.particles=30", "dds.domain_id=7", "map_merge.grid.peaks=4"};
  const std::vector<std::string> argv = RobotRunArguments(o, 3, 120, "/bin/ddslam");
  const std::vector<std::string> start = {"/bin/ddslam", "run",       "/data/Dataset6", "--robot",
                                          "3",           "--backend", "fastslam",       "--vendor",
                                          "cyclonedds",  "--out",     "/out/robot3"};
  ASSERT_GE(argv.size(), start.size());
  EXPECT_TRUE(std::equal(start.begin(), start.end(), argv.begin()));
  const auto has = [&](const std::string& word) { return std::find(argv.begin(), argv.end(), word) != argv.end(); };
  EXPECT_TRUE(has("--skip-bad-lines"));
  EXPECT_FALSE(has("--record"));
  EXPECT_TRUE(has("fastslam.particles=30"));
  EXPECT_FALSE(has("map_merge.grid.peaks=4")) << "map_merge's key goes to map_merge";
  EXPECT_TRUE(has("--sightings-to-merge"));
  launcher::GraphContext context;
  context.bin_dir = "/bin";
  context.root_dir = "/src";
  const std::vector<std::string> merge = MapMergeArguments(o, {1, 3}, 120, context);
  ASSERT_FALSE(merge.empty());
  EXPECT_EQ(merge.front(), "/bin/map_merge");
  const auto merge_has = [&](const std::string& w) { return std::find(merge.begin(), merge.end(), w) != merge.end(); };
  EXPECT_TRUE(merge_has("map_merge.robots=[robot1,robot3]"));
  EXPECT_TRUE(merge_has("map_merge.save_dir=/out/merged"));
  EXPECT_TRUE(merge_has("dds.domain_id=120"));
  EXPECT_TRUE(merge_has("map_merge.grid.peaks=4"));
  EXPECT_FALSE(merge_has("fastslam.particles=30"));
  // The namespace and the shared domain come last, so that they win over what was set.
  EXPECT_EQ(std::vector<std::string>(argv.end() - 4, argv.end()),
            (std::vector<std::string>{"--set", "ns=robot3", "--set", "dds.domain_id=120"}));
  EXPECT_EQ(RobotNamespace(3), "robot3");
}

TEST(Robots, AListOfVendorsIsTakenInTurnByTheRobots) {
  EXPECT_EQ(VendorOfRobot("cyclonedds,fastdds", 1), "cyclonedds");
  EXPECT_EQ(VendorOfRobot("cyclonedds,fastdds", 2), "fastdds");
  EXPECT_EQ(VendorOfRobot("cyclonedds,fastdds", 5), "cyclonedds");
  EXPECT_EQ(VendorOfRobot("fastdds", 4), "fastdds");
  RunOptions o;
  o.dataset = "/data/team.yaml";
  o.out_dir = "/out";
  o.vendor = "cyclonedds,fastdds";
  const std::vector<std::string> argv = RobotRunArguments(o, 2, 99, "/bin/ddslam");
  const auto vendor = std::find(argv.begin(), argv.end(), "--vendor");
  ASSERT_NE(vendor, argv.end());
  EXPECT_EQ(*(vendor + 1), "fastdds");
}

}  // namespace
}  // namespace ddslam::run
