// The data lines of an evaluation text file (see data_lines.hpp).
#include "eval/data_lines.hpp"

#include <fstream>
#include <stdexcept>

namespace ddslam::eval {

void ForEachDataLine(const std::string& path, const std::string& what,
                     const std::function<void(std::istringstream& fields, size_t number)>& read) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the " + what + " file");
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    read(fields, number);
  }
}

}  // namespace ddslam::eval
