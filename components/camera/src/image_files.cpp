// Image folders and videos by their files (see image_files.hpp).
#include "camera/image_files.hpp"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <stdexcept>

namespace ddslam::camera {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool HasExtension(const std::string& name, std::initializer_list<const char*> extensions) {
  const auto dot = name.rfind('.');
  if (dot == std::string::npos) return false;
  const std::string ext = Lower(name.substr(dot + 1));
  return std::any_of(extensions.begin(), extensions.end(), [&ext](const char* e) { return ext == e; });
}

bool IsImageName(const std::string& name) {
  return HasExtension(name, {"png", "jpg", "jpeg", "bmp", "pgm", "ppm", "tif", "tiff"});
}

}  // namespace

bool IsDirectory(const std::string& path) {
  struct stat info {};
  return stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

std::vector<std::string> ListImages(const std::string& folder) {
  DIR* dir = opendir(folder.c_str());
  if (dir == nullptr) throw std::runtime_error(folder + ": cannot open the image folder");
  std::vector<std::string> names;
  while (const dirent* entry = readdir(dir)) {
    const std::string name = entry->d_name;
    if (name[0] != '.' && IsImageName(name)) names.push_back(name);
  }
  closedir(dir);
  if (names.empty()) throw std::runtime_error(folder + ": no images (png, jpg, bmp, pgm, ppm, tif) in the folder");
  std::sort(names.begin(), names.end());
  return names;
}

bool IsImageFolder(const std::string& path) {
  if (!IsDirectory(path)) return false;
  try {
    return !ListImages(path).empty();
  } catch (const std::runtime_error&) {
    return false;
  }
}

bool IsVideoFile(const std::string& path) {
  return !IsDirectory(path) && HasExtension(path, {"avi", "mp4", "mkv", "mov", "webm", "mjpeg", "mjpg"});
}

}  // namespace ddslam::camera
