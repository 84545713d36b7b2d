// Frame sources: image folders in name order with their stamps, videos, and what they refuse.
#include "camera/image_source.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

namespace ddslam::camera {
namespace {

std::string TempDir() {
  std::string dir = ::testing::TempDir() + "frames_XXXXXX";
  EXPECT_NE(mkdtemp(dir.data()), nullptr);
  return dir;
}

// Frame k is a grey image of value 10 k (so its order can be read back).
void WriteFrames(const std::string& dir, const std::vector<std::string>& names) {
  for (size_t k = 0; k < names.size(); ++k) {
    cv::imwrite(dir + "/" + names[k], cv::Mat(48, 64, CV_8UC1, cv::Scalar(static_cast<double>(10 * k))));
  }
}

TEST(FolderSource, FramesComeInNameOrderAtTheRate) {
  const std::string dir = TempDir();
  WriteFrames(dir, {"frame_002.png", "frame_000.png", "frame_001.png"});  // written out of order
  std::ofstream(dir + "/notes.txt") << "not an image";
  SourceSettings s;
  s.fps = 4;
  s.start_stamp_s = 100;
  const auto source = OpenImageSource("folder:" + dir, s);
  const uint8_t expected_value[3] = {10, 20, 0};  // names sorted: 000 (written second), 001, 002
  for (int k = 0; k < 3; ++k) {
    const auto f = source->Next();
    ASSERT_TRUE(f);
    EXPECT_DOUBLE_EQ(f->stamp_s, 100 + k * 0.25);
    EXPECT_EQ(f->image.at<uint8_t>(0, 0), expected_value[k]) << f->name;
  }
  EXPECT_FALSE(source->Next());
  EXPECT_DOUBLE_EQ(source->PacingFps(), 4);
}

TEST(FolderSource, StampsComeFromAStampsFileByLineOrByName) {
  const std::string dir = TempDir();
  WriteFrames(dir, {"a.png", "b.png"});
  std::ofstream(dir + "/plain.txt") << "# stamps\n5.0\n5.5\n";
  std::ofstream(dir + "/named.txt") << "b.png 9.25\na.png 9.0\n";
  SourceSettings s;
  s.stamps_file = dir + "/plain.txt";
  auto source = OpenImageSource(dir, s);
  EXPECT_DOUBLE_EQ(source->Next()->stamp_s, 5.0);
  EXPECT_DOUBLE_EQ(source->Next()->stamp_s, 5.5);
  s.stamps_file = dir + "/named.txt";
  source = OpenImageSource(dir, s);
  EXPECT_DOUBLE_EQ(source->Next()->stamp_s, 9.0);
  EXPECT_DOUBLE_EQ(source->Next()->stamp_s, 9.25);
}

TEST(FolderSource, BadStampsAndEmptyFoldersAreNamed) {
  const std::string dir = TempDir();
  WriteFrames(dir, {"a.png", "b.png"});
  std::ofstream(dir + "/bad.txt") << "1.0\nsoon\n";
  std::ofstream(dir + "/short.txt") << "1.0\n";
  SourceSettings s;
  s.stamps_file = dir + "/bad.txt";
  try {
    OpenImageSource(dir, s);
    ADD_FAILURE() << "a bad stamp was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/bad.txt:2"), std::string::npos) << e.what();
  }
  s.stamps_file = dir + "/short.txt";
  EXPECT_THROW(OpenImageSource(dir, s), std::runtime_error);
  const std::string empty = TempDir();
  try {
    OpenImageSource("folder:" + empty, {});
    ADD_FAILURE() << "an empty folder was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no images"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(IsImageFolder(empty));
  EXPECT_TRUE(IsImageFolder(dir));
}

TEST(FolderSource, AnUnreadableImageIsSkippedAndTheOthersStillCome) {
  const std::string dir = TempDir();
  WriteFrames(dir, {"a.png", "c.png"});
  std::ofstream(dir + "/b.png") << "\x89PNG truncated";
  const auto source = OpenImageSource(dir, {});
  EXPECT_EQ(source->Next()->name, "a.png");
  EXPECT_EQ(source->Next()->name, "c.png");
  EXPECT_NE(source->error().find("b.png"), std::string::npos) << source->error();
  EXPECT_FALSE(source->Next());
}

TEST(VideoSource, AVideoFileGivesEveryFrameOnItsOwnClock) {
  const std::string path = TempDir() + "/clip.avi";
  {
    cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 20.0, cv::Size(64, 48), true);
    ASSERT_TRUE(writer.isOpened());
    for (int k = 0; k < 12; ++k) writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(k * 20, k * 20, k * 20)));
  }
  EXPECT_TRUE(IsVideoFile(path));
  SourceSettings s;
  s.start_stamp_s = 50;
  const auto source = OpenImageSource(path, s);
  int frames = 0;
  while (const auto f = source->Next()) {
    EXPECT_DOUBLE_EQ(f->stamp_s, 50 + frames / 20.0);
    EXPECT_EQ(f->image.cols, 64);
    ++frames;
  }
  EXPECT_EQ(frames, 12);
  EXPECT_THROW(OpenImageSource(TempDir() + "/missing.avi", {}), std::runtime_error);
}

}  // namespace
}  // namespace ddslam::camera
