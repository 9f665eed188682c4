#include "hairl/io/run_record.h"

#include <utility>

#include "hairl/io/checked_file.h"
#include "hairl/io/learning_curve.h"

namespace hairl {

RunRecord::RunRecord(std::string metrics, std::string curve, std::string result,
                     const std::vector<std::string>& columns,
                     int64_t resume_after)
    : metrics_(std::move(metrics)),
      curve_(std::move(curve)),
      result_(std::move(result)),
      log_(metrics_, columns, resume_after) {}

void RunRecord::plot(const std::string& title, double demo_return) const {
  std::string error;
  plot_learning_curve(metrics_, curve_, title, demo_return, &error);
}

void RunRecord::write_result(const std::string& yaml) const {
  write_file_atomically(result_, yaml);
}

}  // namespace hairl
