// Dictionary names (see dictionary.hpp).
#include "aruco/dictionary.hpp"

#include <unistd.h>

#include <opencv2/aruco/dictionary.hpp>
#include <opencv2/core/persistence.hpp>
#include <stdexcept>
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

cv::Ptr<cv::aruco::Dictionary> ReadDictionaryFile(const std::string& path) {
  auto dictionary = cv::makePtr<cv::aruco::Dictionary>();
  if (access(path.c_str(), R_OK) != 0) throw std::runtime_error(path + ": cannot open the dictionary file");
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) throw std::runtime_error(path + ": cannot open the dictionary file");
    if (!dictionary->readDictionary(fs.root()) || dictionary->bytesList.rows == 0) {
      throw std::runtime_error(path + ": not a dictionary (expected nmarkers, markersize, marker_0 ...)");
    }
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": not a dictionary OpenCV can read: " + e.err);
  }
  return dictionary;
}

cv::Ptr<cv::aruco::Dictionary> LoadDictionary(const std::string& name_or_file) {
  if (const std::optional<int> id = DictionaryId(name_or_file)) return cv::aruco::getPredefinedDictionary(*id);
  if (access(name_or_file.c_str(), F_OK) == 0) return ReadDictionaryFile(name_or_file);
  throw std::invalid_argument("unknown dictionary '" + name_or_file + "' (one of " + DictionaryNames() +
                              ", or a dictionary file)");
}

int DictionarySize(int dictionary_id) { return cv::aruco::getPredefinedDictionary(dictionary_id)->bytesList.rows; }

}  // namespace ddslam::aruco
