// Fuzz target: the dataset readers `ddslam replay` and `ddslam run` use on files from users.
// The first byte picks the format: CARMEN (a .clf), CoreSLAM (a .dat), or MRCLAM (a directory whose
// five files are the parts of the input, cut at "====" lines). Every reader must either return a
// dataset or throw DatasetError naming the file and line; with skip_bad_lines it must keep going.
#include <sys/stat.h>

#include <string>

#include "datasets/dataset.hpp"
#include "datasets/records.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ddslam;
  uint8_t selector = 0;
  if (!fuzz::TakeSelector(data, size, selector)) return 0;
  datasets::DatasetOptions options;
  options.skip_bad_lines = (selector & 0x80) != 0;
  std::string path;
  datasets::Format format = datasets::Format::kCarmen;
  switch (selector % 3) {
    case 0: path = fuzz::WriteScratch("log.clf", std::string(reinterpret_cast<const char*>(data), size)); break;
    case 1:
      format = datasets::Format::kCoreslam;
      path = fuzz::WriteScratch("log.dat", std::string(reinterpret_cast<const char*>(data), size));
      break;
    default: {
      format = datasets::Format::kMrclam;
      path = fuzz::ScratchDir() + "/mrclam";
      mkdir(path.c_str(), 0755);
      static const char* const kFiles[] = {"Barcodes.dat", "Landmark_Groundtruth.dat", "Robot1_Groundtruth.dat",
                                           "Robot1_Odometry.dat", "Robot1_Measurement.dat"};
      const auto parts = fuzz::SplitParts(data, size, 5);
      for (size_t i = 0; i < 5; ++i) fuzz::WriteScratch(std::string("mrclam/") + kFiles[i], parts[i]);
      break;
    }
  }
  try {
    const datasets::Dataset dataset = datasets::ReadDataset(path, format, options);
    (void)dataset;
  } catch (const datasets::DatasetError& e) {
    fuzz::Rejected(e);
  }
  return 0;
}
