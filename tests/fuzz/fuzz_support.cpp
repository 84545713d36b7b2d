// Scratch files and input parts for the fuzz targets (see fuzz_support.hpp).
#include "fuzz_support.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace ddslam::fuzz {
namespace {

std::string MakeScratchDir() {
  const char* base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  std::string pattern = std::string(base) + "/ddslam_fuzz_XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("fuzz: cannot create a scratch directory");
  return pattern;
}

// Removes the scratch directory when the process ends normally.
struct ScratchDirectory {
  std::string path = MakeScratchDir();
  ~ScratchDirectory() { std::system(("rm -rf '" + path + "'").c_str()); }
};

}  // namespace

const std::string& ScratchDir() {
  static const ScratchDirectory dir;
  return dir.path;
}

std::string WriteScratch(const std::string& name, const std::string& bytes) {
  const std::string path = ScratchDir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("fuzz: cannot write " + path);
  return path;
}

std::vector<std::string> SplitParts(const uint8_t* data, size_t size, size_t max_parts) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const std::string kSeparator = "\n====\n";
  std::vector<std::string> parts;
  size_t start = 0;
  while (parts.size() + 1 < max_parts) {
    const size_t at = text.find(kSeparator, start);
    if (at == std::string::npos) break;
    parts.push_back(text.substr(start, at + 1 - start));  // each part keeps its last newline
    start = at + kSeparator.size();
  }
  parts.push_back(text.substr(start));
  parts.resize(max_parts);
  return parts;
}

void Rejected(const std::exception& error) {
  static const bool verbose = std::getenv("DDSLAM_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "rejected: %s\n", error.what());
}

}  // namespace ddslam::fuzz
