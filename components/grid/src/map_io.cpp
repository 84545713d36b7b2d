// nav2 map files (see map_io.hpp).
#include "grid/map_io.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace ddslam::grid {
namespace {

[[noreturn]] void Fail(const std::string& file, const std::string& what) { throw MapIoError(file + ": " + what); }

std::string Directory(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash == 0 ? 1 : slash);
}

std::string FileName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

template <typename T>
T Scalar(const YAML::Node& root, const std::string& file, const std::string& key) {
  const YAML::Node node = root[key];
  if (!node) Fail(file, key + ": missing");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    Fail(file, key + ": not a valid value ('" + YAML::Dump(node) + "')");
  }
}

// A PGM header token, skipping whitespace and '#' comments.
std::string PgmToken(std::istream& in) {
  std::string token;
  for (int c = in.get(); c != EOF; c = in.get()) {
    if (c == '#') {
      while (c != EOF && c != '\n') c = in.get();
      if (!token.empty()) break;
    } else if (std::isspace(c)) {
      if (!token.empty()) break;
    } else {
      token.push_back(static_cast<char>(c));
    }
  }
  return token;
}

int PgmNumber(std::istream& in, const std::string& file, const char* what) {
  const std::string token = PgmToken(in);
  char* end = nullptr;
  const long value = std::strtol(token.c_str(), &end, 10);
  if (token.empty() || *end != '\0' || value <= 0 || value > 100000) {
    Fail(file, std::string("PGM header: expected the ") + what + ", found '" + token + "'");
  }
  return static_cast<int>(value);
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& bytes) {
  const std::string temporary = path + ".tmp." + std::to_string(getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) Fail(path, std::string("cannot create: ") + std::strerror(errno));
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(temporary.c_str());
      Fail(path, "write failed: " + why);
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(temporary.c_str());
    Fail(path, std::string("fsync/close failed: ") + std::strerror(errno));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(temporary.c_str());
    Fail(path, "rename failed: " + why);
  }
  // Make the rename itself durable.
  const int dir = ::open(Directory(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

MapMode ParseMapMode(const std::string& name) {
  if (name == "trinary") return MapMode::kTrinary;
  if (name == "scale") return MapMode::kScale;
  if (name == "raw") return MapMode::kRaw;
  throw MapIoError("mode: '" + name + "' is not one of trinary, scale, raw");
}

std::string MapModeName(MapMode mode) {
  switch (mode) {
    case MapMode::kTrinary: return "trinary";
    case MapMode::kScale: return "scale";
    case MapMode::kRaw: return "raw";
  }
  return "trinary";
}

MapMetadata LoadMapMetadata(const std::string& yaml_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    Fail(yaml_path, "cannot open the map file");
  } catch (const YAML::ParserException& e) {
    Fail(yaml_path, "line " + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (!root.IsMap()) Fail(yaml_path, "expected a mapping of map keys");
  static const std::set<std::string> known{"image",           "mode",       "resolution", "origin", "negate",
                                           "occupied_thresh", "free_thresh"};
  for (const auto& entry : root) {
    if (!entry.first.IsScalar()) {
      Fail(yaml_path, "line " + std::to_string(entry.first.Mark().line + 1) + ": a key must be a plain name");
    }
    const std::string key = entry.first.as<std::string>();
    if (known.count(key) == 0) Fail(yaml_path, key + ": unknown key");
  }
  MapMetadata m;
  const std::string image = Scalar<std::string>(root, yaml_path, "image");
  if (image.empty()) Fail(yaml_path, "image: empty");
  m.image_path = image.front() == '/' ? image : Directory(yaml_path) + "/" + image;
  if (root["mode"]) {
    try {
      m.mode = ParseMapMode(Scalar<std::string>(root, yaml_path, "mode"));
    } catch (const MapIoError& e) {
      Fail(yaml_path, e.what());
    }
  }
  m.resolution_m = Scalar<double>(root, yaml_path, "resolution");
  if (!(m.resolution_m > 0) || !std::isfinite(m.resolution_m)) Fail(yaml_path, "resolution: must be > 0");
  const YAML::Node origin = root["origin"];
  if (!origin) Fail(yaml_path, "origin: missing");
  if (!origin.IsSequence() || origin.size() != 3) Fail(yaml_path, "origin: expected [x, y, yaw]");
  try {
    m.origin = {origin[0].as<double>(), origin[1].as<double>(), origin[2].as<double>()};
  } catch (const YAML::Exception&) {
    Fail(yaml_path, "origin: expected three numbers [x, y, yaw]");
  }
  if (!std::isfinite(m.origin.x_m) || !std::isfinite(m.origin.y_m) || !std::isfinite(m.origin.yaw_rad)) {
    Fail(yaml_path, "origin: must be finite");
  }
  m.negate = root["negate"] ? Scalar<int>(root, yaml_path, "negate") != 0 : false;
  m.occupied_thresh = Scalar<double>(root, yaml_path, "occupied_thresh");
  m.free_thresh = Scalar<double>(root, yaml_path, "free_thresh");
  if (!(m.free_thresh >= 0 && m.free_thresh < m.occupied_thresh && m.occupied_thresh <= 1)) {
    Fail(yaml_path, "occupied_thresh/free_thresh: need 0 <= free_thresh < occupied_thresh <= 1 (got " +
                        std::to_string(m.free_thresh) + ", " + std::to_string(m.occupied_thresh) + ")");
  }
  return m;
}

int8_t CellForPixel(uint8_t pixel, const MapMetadata& m) {
  if (m.mode == MapMode::kRaw) return pixel <= 100 ? static_cast<int8_t>(pixel) : int8_t{-1};
  const double shade = pixel / 255.0;
  const double occupancy = m.negate ? shade : 1.0 - shade;
  if (occupancy > m.occupied_thresh) return 100;
  if (occupancy < m.free_thresh) return 0;
  if (m.mode == MapMode::kTrinary) return -1;
  return static_cast<int8_t>(std::lround(100.0 * (occupancy - m.free_thresh) / (m.occupied_thresh - m.free_thresh)));
}

uint8_t PixelForCell(int8_t value, MapMode mode, double occupied_thresh, double free_thresh) {
  if (mode == MapMode::kRaw) return value < 0 ? uint8_t{255} : static_cast<uint8_t>(value);
  if (value < 0 || value > 100) return 205;
  if (mode == MapMode::kScale) return static_cast<uint8_t>(std::lround(255.0 * (100 - value) / 100.0));
  if (value <= std::lround(100 * free_thresh)) return 254;
  if (value >= std::lround(100 * occupied_thresh)) return 0;
  return 205;
}

OccupancyMap LoadMap(const std::string& yaml_path) {
  const MapMetadata m = LoadMapMetadata(yaml_path);
  std::ifstream in(m.image_path, std::ios::binary);
  if (!in) Fail(m.image_path, "cannot open the map image (named by " + yaml_path + ": image)");
  const std::string magic = PgmToken(in);
  if (magic != "P5" && magic != "P2") Fail(m.image_path, "not a PGM image (magic '" + magic + "'; expected P5 or P2)");
  OccupancyMap map;
  map.width = PgmNumber(in, m.image_path, "width");
  map.height = PgmNumber(in, m.image_path, "height");
  const int maxval = PgmNumber(in, m.image_path, "maximum value");
  if (maxval > 255) Fail(m.image_path, "16-bit PGM images are not supported");
  map.resolution_m = m.resolution_m;
  map.origin = m.origin;
  const size_t cells = static_cast<size_t>(map.width) * static_cast<size_t>(map.height);
  // The header's size is checked against the bytes the file really has before anything is allocated:
  // P5 needs one byte per pixel, P2 at least two (a digit and a separator) for all but the last.
  const std::streamoff data_start = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff file_end = in.tellg();
  in.seekg(data_start);
  const size_t data_bytes = data_start >= 0 && file_end >= data_start ? static_cast<size_t>(file_end - data_start) : 0;
  const size_t bytes_needed = magic == "P5" ? cells : 2 * cells - 1;
  if (data_bytes < bytes_needed) {
    Fail(m.image_path, "image data is " + std::to_string(data_bytes) + " bytes, the header says " +
                           std::to_string(map.width) + " x " + std::to_string(map.height) + " (" +
                           std::to_string(bytes_needed) + " bytes at least)");
  }
  std::vector<uint8_t> pixels(cells);
  if (magic == "P5") {
    in.read(reinterpret_cast<char*>(pixels.data()), static_cast<std::streamsize>(cells));
    if (static_cast<size_t>(in.gcount()) != cells) {
      Fail(m.image_path, "image data is " + std::to_string(in.gcount()) + " bytes, the header says " +
                             std::to_string(map.width) + " x " + std::to_string(map.height));
    }
    if (in.peek() != EOF) Fail(m.image_path, "image data is longer than the header's size");
  } else {
    for (size_t i = 0; i < cells; ++i) {
      const std::string token = PgmToken(in);
      char* end = nullptr;
      const long v = std::strtol(token.c_str(), &end, 10);
      if (token.empty() || *end != '\0' || v < 0 || v > maxval) {
        Fail(m.image_path, "pixel " + std::to_string(i) + ": expected 0.." + std::to_string(maxval));
      }
      pixels[i] = static_cast<uint8_t>(v);
    }
  }
  if (maxval != 255) {
    for (uint8_t& p : pixels) p = static_cast<uint8_t>(std::lround(255.0 * p / maxval));
  }
  map.data.resize(cells);
  for (int row = 0; row < map.height; ++row) {  // image rows run top-down, grid rows bottom-up
    const size_t image_row = static_cast<size_t>(map.height - 1 - row) * static_cast<size_t>(map.width);
    for (int col = 0; col < map.width; ++col) {
      map.data[static_cast<size_t>(row) * static_cast<size_t>(map.width) + static_cast<size_t>(col)] =
          CellForPixel(pixels[image_row + static_cast<size_t>(col)], m);
    }
  }
  return map;
}

SavedMapFiles SaveMap(const OccupancyMap& map, const std::string& path_prefix, MapMode mode, double occupied_thresh,
                      double free_thresh) {
  SavedMapFiles files{path_prefix + ".yaml", path_prefix + ".pgm"};
  if (map.width <= 0 || map.height <= 0 ||
      map.data.size() != static_cast<size_t>(map.width) * static_cast<size_t>(map.height)) {
    Fail(files.yaml_path, "the map has " + std::to_string(map.data.size()) + " cells for " + std::to_string(map.width) +
                              " x " + std::to_string(map.height));
  }
  if (!(map.resolution_m > 0) || !std::isfinite(map.resolution_m)) Fail(files.yaml_path, "resolution must be > 0");
  if (!(free_thresh >= 0 && free_thresh < occupied_thresh && occupied_thresh <= 1)) {
    Fail(files.yaml_path, "need 0 <= free_thresh < occupied_thresh <= 1");
  }
  std::string pgm = "P5\n# ddslam map, " + MapModeName(mode) + "\n" + std::to_string(map.width) + " " +
                    std::to_string(map.height) + "\n255\n";
  const size_t header = pgm.size();
  pgm.resize(header + map.data.size());
  for (int row = 0; row < map.height; ++row) {
    const size_t grid_row = static_cast<size_t>(map.height - 1 - row) * static_cast<size_t>(map.width);
    for (int col = 0; col < map.width; ++col) {
      pgm[header + static_cast<size_t>(row) * static_cast<size_t>(map.width) + static_cast<size_t>(col)] =
          static_cast<char>(
              PixelForCell(map.data[grid_row + static_cast<size_t>(col)], mode, occupied_thresh, free_thresh));
    }
  }
  // Thresholds under which the pixels read back as the cells they came from.
  const double written_occupied = mode == MapMode::kScale ? 1.0 : 0.65;
  const double written_free = mode == MapMode::kScale ? 0.0 : 0.196;
  char numbers[256];
  std::snprintf(numbers, sizeof numbers,
                "resolution: %g\norigin: [%.9g, %.9g, %.9g]\nnegate: 0\noccupied_thresh: %g\nfree_thresh: %g\n",
                map.resolution_m, map.origin.x_m, map.origin.y_m, map.origin.yaw_rad, written_occupied, written_free);
  const std::string yaml = "image: " + FileName(files.image_path) + "\nmode: " + MapModeName(mode) + "\n" + numbers;
  WriteFileAtomically(files.image_path, pgm);  // the image first: the YAML never names a missing image
  WriteFileAtomically(files.yaml_path, yaml);
  return files;
}

}  // namespace ddslam::grid
