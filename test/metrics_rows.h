// A run's metrics.csv without its wall-clock columns (seconds,
// steps_per_second, time_*): what two runs of one seed must share, as
// bench/same_results.sh compares them.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace hairl::test {

inline std::string metrics_without_times(const std::string& run) {
  std::ifstream in(run + "/metrics.csv");
  std::string out;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);) {
    std::istringstream cells(line);
    std::string cell;
    for (size_t column = 0; std::getline(cells, cell, ','); ++column) {
      if (column >= keep.size()) {  // the header row
        keep.push_back(cell != "seconds" && cell != "steps_per_second" &&
                       cell.rfind("time_", 0) != 0);
      }
      if (keep[column]) out += cell + ",";
    }
    out += "\n";
  }
  return out;
}

}  // namespace hairl::test
