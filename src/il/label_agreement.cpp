#include "hairl/il/label_agreement.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace hairl {

double label_agreement(const std::vector<int64_t>& predicted,
                       const std::vector<int64_t>& truth, int options) {
  if (predicted.size() != truth.size()) {
    throw std::invalid_argument(
        "label_agreement: " + std::to_string(predicted.size()) +
        " predicted labels for " + std::to_string(truth.size()) + " true ones");
  }
  if (truth.empty()) return 1.0;
  // counts[p][t]: steps labelled p that are truly t.
  std::vector<int64_t> counts(options * options, 0);
  for (size_t i = 0; i < truth.size(); ++i) {
    if (predicted[i] < 0 || predicted[i] >= options || truth[i] < 0 ||
        truth[i] >= options) {
      throw std::invalid_argument("label_agreement: a label is outside 0.." +
                                  std::to_string(options - 1));
    }
    ++counts[predicted[i] * options + truth[i]];
  }
  std::vector<int> renaming(options);
  std::iota(renaming.begin(), renaming.end(), 0);
  int64_t best = 0;
  do {
    int64_t agree = 0;
    for (int p = 0; p < options; ++p)
      agree += counts[p * options + renaming[p]];
    best = std::max(best, agree);
  } while (std::next_permutation(renaming.begin(), renaming.end()));
  return static_cast<double>(best) / truth.size();
}

double many_to_one_agreement(const std::vector<int64_t>& predicted,
                             const std::vector<int64_t>& truth, int options) {
  if (predicted.size() != truth.size()) {
    throw std::invalid_argument(
        "many_to_one_agreement: " + std::to_string(predicted.size()) +
        " predicted labels for " + std::to_string(truth.size()) + " true ones");
  }
  if (truth.empty()) return 1.0;
  int64_t labels = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (predicted[i] < 0 || predicted[i] >= options || truth[i] < 0) {
      throw std::invalid_argument(
          "many_to_one_agreement: a predicted label is outside 0.." +
          std::to_string(options - 1) + " or a true one is negative");
    }
    labels = std::max(labels, truth[i] + 1);
  }
  // counts[p][t]: steps labelled p that are truly t.
  std::vector<int64_t> counts(options * labels, 0);
  for (size_t i = 0; i < truth.size(); ++i) {
    ++counts[predicted[i] * labels + truth[i]];
  }
  int64_t agree = 0;
  for (int p = 0; p < options; ++p) {
    agree += *std::max_element(counts.begin() + p * labels,
                               counts.begin() + (p + 1) * labels);
  }
  return static_cast<double>(agree) / truth.size();
}

}  // namespace hairl
