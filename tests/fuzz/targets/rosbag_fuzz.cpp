// Fuzz target: rosbag2 recordings and ROS 1 bags as `ddslam run BAG` reads them. The first byte picks
// the shape: a single file (the rest of the input: MCAP, sqlite3 or a ROS 1 bag, told apart by their
// content as OpenBag tells them), or a bag directory whose metadata.yaml and .mcap are the
// two parts of the input (cut at a "====" line); and whether the raw reader is walked to the end or
// the bag is read as a dataset (topic choice, the IDL check of every message), strictly or skipping
// bad messages. Each must end or throw BagError / DatasetError naming the file.
#include <sys/stat.h>

#include <string>

#include "bag_dataset.hpp"
#include "datasets/records.hpp"
#include "fuzz_support.hpp"
#include "rosbag/bag_reader.hpp"
#include "rosbag/mcap_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ddslam;
  uint8_t selector = 0;
  if (!fuzz::TakeSelector(data, size, selector)) return 0;
  std::string path;
  if ((selector & 1) == 0) {
    path = fuzz::WriteScratch("recording.mcap", std::string(reinterpret_cast<const char*>(data), size));
  } else {
    path = fuzz::ScratchDir() + "/bag";
    mkdir(path.c_str(), 0755);
    const auto parts = fuzz::SplitParts(data, size, 2);
    fuzz::WriteScratch("bag/metadata.yaml", parts[0]);
    fuzz::WriteScratch("bag/bag_0.mcap", parts[1]);
  }
  const bool lenient = (selector & 4) != 0;
  try {
    if ((selector & 2) == 0) {
      rosbag::BagOptions options;
      options.allow_truncated = lenient;
      const auto reader = rosbag::OpenBag(path, options);
      for (auto message = reader->Next(); message; message = reader->Next()) {
      }
      (void)reader->Topics();
      (void)reader->Notes();
    } else {
      rosbag::BagDatasetOptions options;
      options.skip_bad_messages = lenient;
      (void)rosbag::ReadBagDataset(path, options);
    }
  } catch (const rosbag::BagError& e) {
    fuzz::Rejected(e);
  } catch (const datasets::DatasetError& e) {
    fuzz::Rejected(e);
  }
  return 0;
}
