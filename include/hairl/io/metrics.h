// A CSV file of training metrics, one row per iteration, flushed as it goes
// so that a run killed at any time leaves every finished row readable.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace hairl {

class CsvLog {
 public:
  // Creates `path` with a header line, or appends to it when it exists with
  // the same header (a resumed run). Throws std::runtime_error otherwise.
  // A run resumed from its checkpoint at iteration `resume_after` drops the
  // rows written after it (their first column is above it): the resumed
  // run writes them again.
  CsvLog(const std::string& path, const std::vector<std::string>& columns,
         int64_t resume_after = -1);
  // Throws std::runtime_error when the row cannot be written.
  void row(const std::vector<double>& values);

 private:
  std::string path_;
  std::ofstream out_;
  size_t columns_;
};

}  // namespace hairl
