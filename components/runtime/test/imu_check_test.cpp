// The IMU sample check both IMU readers (the odometry process, tinyslam) use.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/msg_conversions.hpp"

namespace ddslam::msgs {
namespace {

sensor_msgs::msg::dds_::Imu_ Sample() {
  sensor_msgs::msg::dds_::Imu_ imu;
  imu.header().frame_id("imu_link");
  imu.orientation().w(1.0);
  imu.angular_velocity().z(0.3);
  return imu;
}

TEST(CheckImu, TakesTheFieldTheReaderUsesAndNamesWhatIsWrongWithIt) {
  EXPECT_EQ(CheckImu(Sample(), false), "");
  EXPECT_EQ(CheckImu(Sample(), true), "");
  sensor_msgs::msg::dds_::Imu_ no_orientation = Sample();
  no_orientation.orientation_covariance()[0] = -1.0;
  EXPECT_EQ(CheckImu(no_orientation, false), "") << "the rate reader does not need it";
  EXPECT_EQ(CheckImu(no_orientation, true), "no orientation (orientation_covariance[0] is -1)");
  sensor_msgs::msg::dds_::Imu_ no_rate = Sample();
  no_rate.angular_velocity_covariance()[0] = -1.0;
  EXPECT_EQ(CheckImu(no_rate, false), "no angular velocity (angular_velocity_covariance[0] is -1)");
  sensor_msgs::msg::dds_::Imu_ nan_rate = Sample();
  nan_rate.angular_velocity().z(std::nan(""));
  EXPECT_EQ(CheckImu(nan_rate, false), "angular velocity has a NaN or infinite component");
  sensor_msgs::msg::dds_::Imu_ long_quaternion = Sample();
  long_quaternion.orientation().z(1.0);
  EXPECT_NE(CheckImu(long_quaternion, true).find("not a unit quaternion"), std::string::npos);
  EXPECT_EQ(CheckImu(long_quaternion, false), "") << "the rate reader does not read it";
}

}  // namespace
}  // namespace ddslam::msgs
