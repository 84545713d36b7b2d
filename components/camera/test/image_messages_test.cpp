// Image messages: every accepted encoding, and the malformed frames a peer may send.
#include "image_messages.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "runtime/msg_conversions.hpp"

namespace ddslam::camera {
namespace {

cv::Mat Pattern() {
  cv::Mat bgr(30, 40, CV_8UC3);
  for (int r = 0; r < bgr.rows; ++r)
    for (int c = 0; c < bgr.cols; ++c) bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(c * 6, r * 8, 100);
  return bgr;
}

TEST(ImageMessages, EveryEncodingBecomesTheSameGrey) {
  const cv::Mat bgr = Pattern();
  sensor_msgs::msg::dds_::Image_ m = ToImageMsg(bgr, 12.5, "camera_optical_frame");
  EXPECT_EQ(m.encoding(), "bgr8");
  EXPECT_EQ(m.step(), 120u);
  EXPECT_DOUBLE_EQ(msgs::ToSeconds(m.header().stamp()), 12.5);
  cv::Mat from_bgr, from_rgb, from_mono;
  ASSERT_EQ(ToGrey(m, from_bgr), "");
  // The same pixels as rgb8: channels swapped in the data.
  sensor_msgs::msg::dds_::Image_ rgb = m;
  rgb.encoding("rgb8");
  for (size_t i = 0; i + 2 < rgb.data().size(); i += 3) std::swap(rgb.data()[i], rgb.data()[i + 2]);
  ASSERT_EQ(ToGrey(rgb, from_rgb), "");
  EXPECT_EQ(cv::norm(from_bgr, from_rgb, cv::NORM_INF), 0);
  ASSERT_EQ(ToGrey(ToImageMsg(from_bgr, 0, "c"), from_mono), "");
  EXPECT_EQ(cv::norm(from_bgr, from_mono, cv::NORM_INF), 0);
  // A padded row (step > width x channels) is honoured.
  sensor_msgs::msg::dds_::Image_ padded = ToImageMsg(from_bgr, 0, "c");
  std::vector<uint8_t> rows;
  for (uint32_t r = 0; r < padded.height(); ++r) {
    rows.insert(rows.end(), padded.data().begin() + r * 40, padded.data().begin() + (r + 1) * 40);
    rows.insert(rows.end(), {0, 0, 0, 0});
  }
  padded.step(44);
  padded.data(rows);
  cv::Mat from_padded;
  ASSERT_EQ(ToGrey(padded, from_padded), "");
  EXPECT_EQ(cv::norm(from_bgr, from_padded, cv::NORM_INF), 0);
}

TEST(ImageMessages, MalformedFramesAreRefusedWithTheReason) {
  const sensor_msgs::msg::dds_::Image_ good = ToImageMsg(Pattern(), 1, "c");
  cv::Mat grey;
  auto bad = good;
  bad.data().resize(bad.data().size() - 1);
  EXPECT_NE(ToGrey(bad, grey).find("bytes"), std::string::npos);
  bad = good;
  bad.encoding("16UC1");
  EXPECT_NE(ToGrey(bad, grey).find("encoding"), std::string::npos);
  bad = good;
  bad.width(100000);
  bad.step(300000);
  EXPECT_NE(ToGrey(bad, grey).find("larger than"), std::string::npos);
  bad = good;
  bad.step(10);
  EXPECT_NE(ToGrey(bad, grey).find("step"), std::string::npos);
  bad = good;
  bad.width(0);
  EXPECT_NE(ToGrey(bad, grey).find("empty"), std::string::npos);
}

TEST(ImageMessages, CompressedFramesDecodeAndBadOnesAreRefused) {
  const cv::Mat bgr = Pattern();
  cv::Mat grey, reference;
  cv::cvtColor(bgr, reference, cv::COLOR_BGR2GRAY);
  const auto png = ToCompressedMsg(bgr, 2, "c", 90, true);
  EXPECT_EQ(png.format(), "png");
  ASSERT_EQ(ToGrey(png, grey), "");
  EXPECT_LE(cv::norm(grey, reference, cv::NORM_INF), 1);
  const auto jpeg = ToCompressedMsg(bgr, 2, "c", 95);
  ASSERT_EQ(ToGrey(jpeg, grey), "");
  EXPECT_EQ(grey.cols, 40);
  auto truncated = jpeg;
  truncated.data().resize(20);
  EXPECT_NE(ToGrey(truncated, grey), "");
  truncated = jpeg;  // cut after the header: libjpeg would fill the rest with grey
  truncated.data().resize(jpeg.data().size() / 2);
  EXPECT_NE(ToGrey(truncated, grey).find("truncated JPEG"), std::string::npos) << ToGrey(truncated, grey);
  auto noise = jpeg;
  noise.data() = std::vector<uint8_t>(500, 0x5a);
  EXPECT_NE(ToGrey(noise, grey), "");
  auto unknown = jpeg;
  unknown.format("webp");
  EXPECT_NE(ToGrey(unknown, grey).find("format"), std::string::npos);
  // A JPEG header claiming 60000 x 60000 is refused before anything is allocated.
  auto huge = jpeg;
  for (size_t i = 2; i + 9 < huge.data().size(); i += 2 + (huge.data()[i + 2] << 8 | huge.data()[i + 3])) {
    if (huge.data()[i + 1] == 0xC0) {
      huge.data()[i + 5] = 0xEA, huge.data()[i + 6] = 0x60, huge.data()[i + 7] = 0xEA, huge.data()[i + 8] = 0x60;
      break;
    }
  }
  EXPECT_NE(ToGrey(huge, grey).find("60000x60000"), std::string::npos) << ToGrey(huge, grey);
}

TEST(ImageMessages, CameraInfoCarriesTheCalibrationAndRefusesAnUncalibratedOne) {
  CameraCalibration c = IdealCalibration(640, 480, 500, 510, 320, 240);
  c.d = {0.1, -0.2, 0, 0, 0.05};
  CameraCalibration back;
  ASSERT_EQ(FromCameraInfoMsg(ToCameraInfoMsg(c, 3, "cam"), back), "");
  EXPECT_EQ(back.k, c.k);
  EXPECT_EQ(back.d, c.d);
  EXPECT_EQ(back.width_px, 640);
  EXPECT_NE(FromCameraInfoMsg(ToCameraInfoMsg(CameraCalibration{}, 3, "cam"), back).find("uncalibrated"),
            std::string::npos);
  c.k[2] = 5000;  // principal point outside the image
  EXPECT_NE(FromCameraInfoMsg(ToCameraInfoMsg(c, 3, "cam"), back), "");
}

}  // namespace
}  // namespace ddslam::camera
