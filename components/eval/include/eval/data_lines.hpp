#pragma once
// The data lines of an evaluation text file (TUM trajectories, relations): blank lines and '#'
// comments skipped, each other line handed over with its 1-based number for errors "FILE:LINE: ...".
#include <functional>
#include <sstream>
#include <string>

namespace ddslam::eval {

// Calls `read(fields, number)` for each data line of `path`; throws std::runtime_error
// "PATH: cannot open the WHAT file" when it cannot be read.
void ForEachDataLine(const std::string& path, const std::string& what,
                     const std::function<void(std::istringstream& fields, size_t number)>& read);

}  // namespace ddslam::eval
