#pragma once
// Image folders and videos told apart by their files alone (no OpenCV): what the replay checks
// before it opens one, in builds with or without the camera parts.
#include <string>
#include <vector>

namespace ddslam::camera {

// The image files of a folder (png, jpg, jpeg, bmp, pgm, ppm, tif, tiff), sorted by name; throws
// std::runtime_error naming the folder when it cannot be opened or holds none.
std::vector<std::string> ListImages(const std::string& folder);

// True if `path` is a directory holding at least one image, or a video file by its extension.
bool IsImageFolder(const std::string& path);
bool IsVideoFile(const std::string& path);
// True if `path` names a directory.
bool IsDirectory(const std::string& path);

}  // namespace ddslam::camera
