#pragma once
// ArUco dictionaries by the names OpenCV and ROS aruco packages use (DICT_4X4_50 ... DICT_ARUCO_ORIGINAL,
// DICT_APRILTAG_36h11).
#include <optional>
#include <string>

namespace ddslam::aruco {

// OpenCV's PREDEFINED_DICTIONARY_NAME for `name`, or nullopt.
std::optional<int> DictionaryId(const std::string& name);
// The accepted names, comma separated (for error messages).
std::string DictionaryNames();
// How many markers the dictionary holds (ids are 0 .. count - 1).
int DictionarySize(int dictionary_id);

}  // namespace ddslam::aruco
