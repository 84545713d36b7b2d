#pragma once
// ArUco dictionaries by the names OpenCV and ROS aruco packages use (DICT_4X4_50 ... DICT_ARUCO_ORIGINAL,
// DICT_APRILTAG_36h11).
#include <opencv2/aruco/dictionary.hpp>
#include <optional>
#include <string>

namespace ddslam::aruco {

// OpenCV's PREDEFINED_DICTIONARY_NAME for `name`, or nullopt.
std::optional<int> DictionaryId(const std::string& name);
// The accepted names, comma separated (for error messages).
std::string DictionaryNames();
// How many markers the dictionary holds (ids are 0 .. count - 1).
int DictionarySize(int dictionary_id);

// A custom dictionary from an OpenCV FileStorage file (nmarkers, markersize, marker_0 ... as
// cv::aruco::Dictionary::writeDictionary writes it, e.g. the tutorial's tutorial_dict.yml); throws
// std::runtime_error naming the file.
cv::Ptr<cv::aruco::Dictionary> ReadDictionaryFile(const std::string& path);

// What a `dictionary` setting names: a predefined dictionary by its name, else a readable
// dictionary file. Throws std::invalid_argument for a name that is neither (listing the names),
// std::runtime_error for a file that is not a dictionary.
cv::Ptr<cv::aruco::Dictionary> LoadDictionary(const std::string& name_or_file);

}  // namespace ddslam::aruco
