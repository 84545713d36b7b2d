#pragma once
// What the fuzz targets share: a scratch directory for the readers that take a path, the input cut
// into parts, and the entry point every target defines (libFuzzer's, also driven by replay_main.cpp).
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace ddslam::fuzz {

// A directory of this process's own (in /dev/shm when it exists), removed at exit.
const std::string& ScratchDir();

// Writes `bytes` to ScratchDir()/name (replacing it) and returns the path.
std::string WriteScratch(const std::string& name, const std::string& bytes);

// The input cut at each line "====" into at most `max_parts` parts (the last keeps the rest);
// missing parts are empty. Seeds join real files this way.
std::vector<std::string> SplitParts(const uint8_t* data, size_t size, size_t max_parts);

// Called with the error a reader rejected an input with: printed when DDSLAM_FUZZ_VERBOSE is set
// (to see what a seed reaches), else nothing.
void Rejected(const std::exception& error);

// Takes the input's first byte as the selector of the target's variant (format, options); false
// for an empty input.
inline bool TakeSelector(const uint8_t*& data, size_t& size, uint8_t& selector) {
  if (size < 1) return false;
  selector = data[0];
  ++data;
  --size;
  return true;
}

}  // namespace ddslam::fuzz
