// The per-iteration record: metrics.csv's columns and rows, the console line.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "hairl/il/progress.h"

namespace hairl {
namespace {

// One record: each CSV column has its value, the PPO ones from PpoStats.
TEST(Progress, RowsFollowTheColumns) {
  TrainerProgress p;
  p.iteration = 7;
  p.ppo.entropy_low = -3.5;
  p.option_agreement = 0.25;
  const std::vector<std::string> columns = progress_columns();
  const std::vector<double> row = progress_row(p);
  ASSERT_EQ(row.size(), columns.size());
  EXPECT_EQ(columns.front(), "iteration");
  EXPECT_EQ(row.front(), 7.0);
  EXPECT_EQ(columns.back(), "option_agreement");
  EXPECT_EQ(row.back(), 0.25);
  const auto entropy_low =
      std::find(columns.begin(), columns.end(), "entropy_low");
  ASSERT_NE(entropy_low, columns.end());
  EXPECT_EQ(row[entropy_low - columns.begin()], -3.5);
  // The budget and the best return are the message's, not the CSV's.
  EXPECT_EQ(std::count(columns.begin(), columns.end(), "iterations"), 0);
  EXPECT_EQ(progress_line(p).rfind("iter    7/0", 0), 0u) << progress_line(p);
}

}  // namespace
}  // namespace hairl
