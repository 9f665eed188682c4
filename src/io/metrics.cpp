#include "hairl/io/metrics.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "hairl/io/checked_file.h"

namespace hairl {

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& columns,
               int64_t resume_after)
    : path_(path), columns_(columns.size()) {
  std::string header;
  for (const auto& c : columns) header += (header.empty() ? "" : ",") + c;
  std::ifstream existing(path);
  std::string first;
  const bool exists = existing.good() && std::getline(existing, first);
  if (exists && first != header) {
    throw std::runtime_error("metrics file '" + path +
                             "' has other columns; expected: " + header);
  }
  if (exists && resume_after >= 0) {
    std::string kept = header + '\n';
    for (std::string line; std::getline(existing, line);) {
      if (!line.empty() && std::atof(line.c_str()) <= resume_after) {
        kept += line + '\n';
      }
    }
    write_file_atomically(path, kept);
  }
  out_.open(path, std::ios::app);
  if (!out_)
    throw std::runtime_error("cannot write metrics file '" + path + "'");
  if (!exists) out_ << header << '\n' << std::flush;
}

void CsvLog::row(const std::vector<double>& values) {
  if (values.size() != columns_) {
    throw std::invalid_argument(
        "metrics row has " + std::to_string(values.size()) +
        " values; expected " + std::to_string(columns_));
  }
  std::ostringstream line;
  line.precision(10);
  for (size_t i = 0; i < values.size(); ++i)
    line << (i ? "," : "") << values[i];
  out_ << line.str() << '\n' << std::flush;
  if (!out_) {
    throw std::runtime_error("cannot append to metrics file '" + path_ +
                             "' (is the disk full?)");
  }
}

}  // namespace hairl
