// nav2 map files: golden files load to known cells, saving reproduces them byte for byte, and each
// kind of bad file is a clear error naming the file and key.
#include "grid/map_io.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace ddslam::grid {
namespace {

std::string DataPath(const std::string& name) {
  const char* root = std::getenv("DDSLAM_SOURCE_DIR");
  return std::string(root != nullptr ? root : ".") + "/components/grid/test/data/" + name;
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh directory per test.
class MapIo : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "ddslam_map_io_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ + "/" + name, std::ios::binary) << text;
    return dir_ + "/" + name;
  }
  std::string ErrorOf(const std::string& yaml) {
    try {
      LoadMap(yaml);
    } catch (const MapIoError& e) {
      return e.what();
    }
    return "no error";
  }
  std::string dir_;
};

// The cells of the golden map, bottom row first.
const std::vector<int8_t> kTinyCells{100, -1, 0, 0, 0, 0, 100, -1, 0, 100, -1, 0};

// The golden map (tiny.yaml + tiny.pgm) as a map in memory.
OccupancyMap TinyMap() {
  OccupancyMap map;
  map.resolution_m = 0.5;
  map.width = 4;
  map.height = 3;
  map.origin = {-1.0, 2.0, 0.0};
  map.data = kTinyCells;
  return map;
}

TEST_F(MapIo, LoadsTheGoldenTrinaryMap) {
  const OccupancyMap map = LoadMap(DataPath("tiny.yaml"));
  EXPECT_EQ(map.width, 4);
  EXPECT_EQ(map.height, 3);
  EXPECT_DOUBLE_EQ(map.resolution_m, 0.5);
  EXPECT_DOUBLE_EQ(map.origin.x_m, -1.0);
  EXPECT_DOUBLE_EQ(map.origin.y_m, 2.0);
  EXPECT_EQ(map.data, kTinyCells);
}

TEST_F(MapIo, SavingReproducesTheGoldenFilesAndReloads) {
  const OccupancyMap map = TinyMap();
  const SavedMapFiles files = SaveMap(map, dir_ + "/tiny");
  EXPECT_EQ(files.yaml_path, dir_ + "/tiny.yaml");
  EXPECT_EQ(ReadBytes(files.image_path), ReadBytes(DataPath("tiny.pgm")));
  const OccupancyMap again = LoadMap(files.yaml_path);
  EXPECT_EQ(again.data, kTinyCells);
  EXPECT_DOUBLE_EQ(again.origin.y_m, 2.0);
  // No temporary files are left next to the map.
  EXPECT_EQ(std::system(("test $(ls '" + dir_ + "' | wc -l) -eq 2").c_str()), 0);
}

TEST_F(MapIo, LoadsAnAsciiPgmInScaleMode) {
  const OccupancyMap map = LoadMap(DataPath("tiny_ascii.yaml"));
  // 50 of 100 is pixel 128: occupancy 1 - 128/255 = 0.498, scaled between the thresholds to 62.
  const std::vector<int8_t> expected{100, 62, 0, 0, 0, 0, 100, 62, 0, 100, 62, 0};
  EXPECT_EQ(map.data, expected);
}

TEST_F(MapIo, ModesFollowNav2) {
  EXPECT_EQ(PixelForCell(0, MapMode::kTrinary, 0.65, 0.25), 254);
  EXPECT_EQ(PixelForCell(25, MapMode::kTrinary, 0.65, 0.25), 254);
  EXPECT_EQ(PixelForCell(50, MapMode::kTrinary, 0.65, 0.25), 205);
  EXPECT_EQ(PixelForCell(65, MapMode::kTrinary, 0.65, 0.25), 0);
  EXPECT_EQ(PixelForCell(-1, MapMode::kTrinary, 0.65, 0.25), 205);
  EXPECT_EQ(PixelForCell(40, MapMode::kScale, 0.65, 0.25), 153);  // 255 * 60 / 100
  EXPECT_EQ(PixelForCell(-1, MapMode::kScale, 0.65, 0.25), 205);
  EXPECT_EQ(PixelForCell(37, MapMode::kRaw, 0.65, 0.25), 37);
  EXPECT_EQ(PixelForCell(-1, MapMode::kRaw, 0.65, 0.25), 255);
  MapMetadata raw;
  raw.mode = MapMode::kRaw;
  EXPECT_EQ(CellForPixel(37, raw), 37);
  EXPECT_EQ(CellForPixel(255, raw), -1);
  MapMetadata negated;
  negated.negate = true;
  EXPECT_EQ(CellForPixel(0, negated), 0);  // black is free when negated
  EXPECT_EQ(CellForPixel(255, negated), 100);
}

TEST_F(MapIo, RawModeRoundTripsEveryValue) {
  OccupancyMap map;
  map.width = 102;
  map.height = 1;
  for (int v = -1; v <= 100; ++v) map.data.push_back(static_cast<int8_t>(v));
  const auto files = SaveMap(map, dir_ + "/raw", MapMode::kRaw);
  EXPECT_EQ(LoadMap(files.yaml_path).data, map.data);
}

TEST_F(MapIo, InvalidYamlNamesTheFileAndLine) {
  const std::string yaml = Write("bad.yaml", "image: tiny.pgm\nresolution: [0.5\norigin: [0, 0, 0]\n");
  const std::string error = ErrorOf(yaml);
  EXPECT_NE(error.find(yaml + ": line"), std::string::npos) << error;
  EXPECT_NE(error.find("invalid YAML"), std::string::npos) << error;
}

TEST_F(MapIo, MissingImageIsNamed) {
  const std::string yaml = Write("m.yaml",
                                 "image: nowhere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                 "occupied_thresh: 0.65\nfree_thresh: 0.25\n");
  const std::string error = ErrorOf(yaml);
  EXPECT_NE(error.find(dir_ + "/nowhere.pgm: cannot open the map image"), std::string::npos) << error;
}

TEST_F(MapIo, ThresholdsMustBeOrdered) {
  Write("tiny.pgm", ReadBytes(DataPath("tiny.pgm")));
  const std::string yaml = Write("m.yaml",
                                 "image: tiny.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                 "occupied_thresh: 0.2\nfree_thresh: 0.25\n");
  const std::string error = ErrorOf(yaml);
  EXPECT_NE(error.find(yaml + ": occupied_thresh/free_thresh: need 0 <= free_thresh < occupied_thresh"),
            std::string::npos)
      << error;
}

TEST_F(MapIo, ImageShorterThanItsHeaderIsRejected) {
  Write("short.pgm", "P5\n4 3\n255\n\xfe\xfe\xfe");
  const std::string yaml = Write("m.yaml",
                                 "image: short.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                 "occupied_thresh: 0.65\nfree_thresh: 0.25\n");
  const std::string error = ErrorOf(yaml);
  EXPECT_NE(error.find("short.pgm: image data is 3 bytes, the header says 4 x 3"), std::string::npos) << error;
}

// A header's size is checked against the file before the pixels are allocated: a 19-byte file that claims
// 99999 x 99999 (10 GB) is refused at once, without the process's peak memory growing.
TEST_F(MapIo, AHugeHeaderOnATinyFileIsRefusedBeforeAnythingIsAllocated) {
  for (const std::string magic : {"P5", "P2"}) {
    Write("huge.pgm", magic + "\n99999 99999\n255\n\xfe\xfe");
    const std::string yaml = Write("m.yaml",
                                   "image: huge.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                   "occupied_thresh: 0.65\nfree_thresh: 0.25\n");
    rusage before{};
    getrusage(RUSAGE_SELF, &before);
    const std::string error = ErrorOf(yaml);
    rusage after{};
    getrusage(RUSAGE_SELF, &after);
    EXPECT_NE(error.find("huge.pgm: image data is 2 bytes, the header says 99999 x 99999"), std::string::npos)
        << magic << ": " << error;
    EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 64 * 1024) << magic << ": peak RSS grew (KiB)";
  }
}

TEST_F(MapIo, KeysAreChecked) {
  Write("tiny.pgm", ReadBytes(DataPath("tiny.pgm")));
  const std::string base = "image: tiny.pgm\nresolution: 0.1\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n";
  EXPECT_NE(ErrorOf(Write("a.yaml", base + "origin: [0, 0, 0]\nresolutoin: 2\n")).find("resolutoin: unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Write("b.yaml", base + "origin: [0, 0]\n")).find("origin: expected [x, y, yaw]"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Write("c.yaml", base + "origin: [0, 0, 0]\nmode: fancy\n")).find("'fancy' is not one of"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Write("d.yaml", "image: tiny.pgm\norigin: [0, 0, 0]\n")).find("resolution: missing"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Write("e.pgm.yaml", base + "origin: [0, 0, 0]\n")).find("no error"), std::string::npos);
  Write("png.pgm", "\x89PNG....");
  EXPECT_NE(ErrorOf(Write("f.yaml", "image: png.pgm\n" + base.substr(base.find('\n') + 1) + "origin: [0, 0, 0]\n"))
                .find("not a PGM image"),
            std::string::npos);
}

TEST_F(MapIo, SaveRejectsInconsistentMaps) {
  OccupancyMap map;
  map.width = 4;
  map.height = 3;
  map.data.resize(5);
  EXPECT_THROW(SaveMap(map, dir_ + "/x"), MapIoError);
  EXPECT_THROW(SaveMap(map, "/nonexistent-dir/x"), MapIoError);
}

}  // namespace
}  // namespace ddslam::grid

#include <zlib.h>

#include "grid/map_image.hpp"

namespace ddslam::grid {
namespace {

uint32_t BigEndian(const std::string& s, size_t at) {
  return (static_cast<uint32_t>(static_cast<uint8_t>(s[at])) << 24) |
         (static_cast<uint32_t>(static_cast<uint8_t>(s[at + 1])) << 16) |
         (static_cast<uint32_t>(static_cast<uint8_t>(s[at + 2])) << 8) | static_cast<uint8_t>(s[at + 3]);
}

TEST_F(MapIo, PngHoldsTheRenderedMapWithTheDrawing) {
  const OccupancyMap map = TinyMap();
  RgbImage image = RenderMap(map, 2);
  ASSERT_EQ(image.width, 8);
  ASSERT_EQ(image.height, 6);
  DrawCross(image, map, 2, {-0.75, 2.25}, 0, {255, 0, 0});  // centre of cell (0, 0): bottom-left
  const std::string path = dir_ + "/m.png";
  WritePng(path, image);
  const std::string png = ReadBytes(path);
  ASSERT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  ASSERT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(BigEndian(png, 16), 8u);
  EXPECT_EQ(BigEndian(png, 20), 6u);
  const size_t idat = png.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  const uint32_t length = BigEndian(png, idat - 4);
  // Every chunk's CRC covers its type and data.
  const std::string typed = png.substr(idat, 4 + length);
  EXPECT_EQ(BigEndian(png, idat + 4 + length),
            crc32(0L, reinterpret_cast<const Bytef*>(typed.data()), static_cast<uInt>(typed.size())));
  std::string raw(static_cast<size_t>(6 * (1 + 8 * 3)), '\0');
  uLongf raw_size = raw.size();
  ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(raw.data()), &raw_size,
                       reinterpret_cast<const Bytef*>(png.data() + idat + 4), length),
            Z_OK);
  ASSERT_EQ(raw_size, raw.size());
  const auto pixel = [&](int x, int y) { return static_cast<uint8_t>(raw[static_cast<size_t>(y * 25 + 1 + x * 3)]); };
  EXPECT_EQ(pixel(0, 0), 254);  // top-left cell (0, 2): free
  EXPECT_EQ(pixel(2, 0), 0);    // cell (1, 2): occupied
  EXPECT_EQ(pixel(4, 0), 205);  // cell (2, 2): unknown
  EXPECT_EQ(pixel(0, 5), 0);    // bottom-left cell (0, 0): occupied
  EXPECT_EQ(pixel(1, 5), 255);  // ... with the one-pixel red cross at its centre
  EXPECT_EQ(static_cast<uint8_t>(raw[static_cast<size_t>(5 * 25 + 1 + 1 * 3 + 1)]), 0);  // green channel
}

}  // namespace
}  // namespace ddslam::grid
