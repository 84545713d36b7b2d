// A 3D sensor's mount composed from static transforms, as ZYX Euler angles.
#include "lidar_ingest/mount_chain.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ddslam::lidar_ingest {
namespace {

Eigen::Quaterniond Rpy(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(ToIsometry(Mount3{0, 0, 0, roll, pitch, yaw}).linear());
}

TEST(MountChain, ComposesTheChainFromTheSensorToTheBase) {
  MountChain chain;
  // base_footprint -> base_link 0.1 m up; base_link -> velodyne 0.2 m ahead, 0.3 m up, pitched 0.1
  // rad down and turned 0.5 rad left.
  ASSERT_EQ(chain.Add("base_footprint", "base_link", {0, 0, 0.1}, Eigen::Quaterniond::Identity()), "");
  ASSERT_EQ(chain.Add("base_link", "velodyne", {0.2, 0, 0.3}, Rpy(0.0, 0.1, 0.5)), "");
  const std::optional<Mount3> m = chain.MountOf("base_footprint", "velodyne");
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->x_m, 0.2, 1e-12);
  EXPECT_NEAR(m->z_m, 0.4, 1e-12);
  EXPECT_NEAR(m->pitch_rad, 0.1, 1e-12);
  EXPECT_NEAR(m->yaw_rad, 0.5, 1e-12);
  EXPECT_NEAR(m->roll_rad, 0.0, 1e-12);
  EXPECT_TRUE(chain.MountOf("base_link", "velodyne"));
  EXPECT_FALSE(chain.MountOf("base_footprint", "camera")) << "no chain";
  EXPECT_FALSE(chain.MountOf("odom", "velodyne")) << "not connected to that base";
  const std::optional<Mount3> same = chain.MountOf("base_link", "base_link");
  ASSERT_TRUE(same);
  EXPECT_EQ(same->z_m, 0.0);
}

TEST(MountChain, EulerAnglesRoundTrip) {
  for (const Mount3& m : {Mount3{1, 2, 3, 0.2, -0.3, 2.5}, Mount3{0, 0, 0, -1.0, 0.7, -3.0}}) {
    const Mount3 back = ToMount(ToIsometry(m));
    EXPECT_NEAR(back.roll_rad, m.roll_rad, 1e-12);
    EXPECT_NEAR(back.pitch_rad, m.pitch_rad, 1e-12);
    EXPECT_NEAR(back.yaw_rad, m.yaw_rad, 1e-12);
    EXPECT_NEAR(back.z_m, m.z_m, 1e-12);
  }
}

TEST(MountChain, RefusesTransformsThatAreNotRigid) {
  MountChain chain;
  EXPECT_NE(chain.Add("a", "b", {std::nan(""), 0, 0}, Eigen::Quaterniond::Identity()), "");
  EXPECT_NE(chain.Add("a", "b", {0, 0, 0}, Eigen::Quaterniond(2, 0, 0, 0)), "");
  EXPECT_FALSE(chain.MountOf("a", "b"));
  // A cycle (a -> b -> a) ends at the depth limit, not in a loop.
  ASSERT_EQ(chain.Add("b", "a", {0, 0, 0}, Eigen::Quaterniond::Identity()), "");
  ASSERT_EQ(chain.Add("a", "b", {0, 0, 0}, Eigen::Quaterniond::Identity()), "");
  EXPECT_FALSE(chain.MountOf("base", "a"));
}

}  // namespace
}  // namespace ddslam::lidar_ingest
