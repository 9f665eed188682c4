// A CSV file of training metrics, one row per iteration, flushed as it goes
// so that a run killed at any time leaves every finished row readable.
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace hairl {

class CsvLog {
 public:
  // Creates `path` with a header line, or appends to it when it exists with
  // the same header (a resumed run). Throws std::runtime_error otherwise.
  CsvLog(const std::string& path, const std::vector<std::string>& columns);
  void row(const std::vector<double>& values);

 private:
  std::ofstream out_;
  size_t columns_;
};

}  // namespace hairl
