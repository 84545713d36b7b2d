// Dictionary names (see dictionary.hpp).
#include "aruco/dictionary.hpp"

#include <opencv2/aruco/dictionary.hpp>
#include <utility>
#include <vector>

namespace ddslam::aruco {
namespace {

const std::vector<std::pair<const char*, int>>& Names() {
  using namespace cv::aruco;
  static const std::vector<std::pair<const char*, int>> names = {
      {"DICT_4X4_50", DICT_4X4_50},
      {"DICT_4X4_100", DICT_4X4_100},
      {"DICT_4X4_250", DICT_4X4_250},
      {"DICT_4X4_1000", DICT_4X4_1000},
      {"DICT_5X5_50", DICT_5X5_50},
      {"DICT_5X5_100", DICT_5X5_100},
      {"DICT_5X5_250", DICT_5X5_250},
      {"DICT_5X5_1000", DICT_5X5_1000},
      {"DICT_6X6_50", DICT_6X6_50},
      {"DICT_6X6_100", DICT_6X6_100},
      {"DICT_6X6_250", DICT_6X6_250},
      {"DICT_6X6_1000", DICT_6X6_1000},
      {"DICT_7X7_50", DICT_7X7_50},
      {"DICT_7X7_100", DICT_7X7_100},
      {"DICT_7X7_250", DICT_7X7_250},
      {"DICT_7X7_1000", DICT_7X7_1000},
      {"DICT_ARUCO_ORIGINAL", DICT_ARUCO_ORIGINAL},
      {"DICT_APRILTAG_16h5", DICT_APRILTAG_16h5},
      {"DICT_APRILTAG_25h9", DICT_APRILTAG_25h9},
      {"DICT_APRILTAG_36h10", DICT_APRILTAG_36h10},
      {"DICT_APRILTAG_36h11", DICT_APRILTAG_36h11},
  };
  return names;
}

}  // namespace

std::optional<int> DictionaryId(const std::string& name) {
  for (const auto& [n, id] : Names()) {
    if (name == n) return id;
  }
  return std::nullopt;
}

std::string DictionaryNames() {
  std::string out;
  for (const auto& entry : Names()) out += (out.empty() ? "" : ", ") + std::string(entry.first);
  return out;
}

int DictionarySize(int dictionary_id) { return cv::aruco::getPredefinedDictionary(dictionary_id)->bytesList.rows; }

}  // namespace ddslam::aruco
