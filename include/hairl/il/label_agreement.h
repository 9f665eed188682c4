// How well option labels found without supervision match known ones (the
// demonstrator's annotations, a task's stages). Options are named
// arbitrarily, so both measures rename them first.
#pragma once

#include <cstdint>
#include <vector>

namespace hairl {

// The fraction of steps where `predicted` equals `truth` after the best
// renaming of the predicted options (labels are arbitrary up to a
// permutation). Both in 0..options-1, the same length.
double label_agreement(const std::vector<int64_t>& predicted,
                       const std::vector<int64_t>& truth, int options);

// The same fraction when each predicted option (0..options-1) stands for
// the true label it most often coincides with: several options may share
// one (a skill learned twice), so it is at least label_agreement. `truth`
// holds any non-negative labels.
double many_to_one_agreement(const std::vector<int64_t>& predicted,
                             const std::vector<int64_t>& truth, int options);

}  // namespace hairl
