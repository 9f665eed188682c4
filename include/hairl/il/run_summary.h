// The report a finished run ends with, the same from hairl_train and
// trainer_node (train.launch).
#pragma once

#include <string>

#include "hairl/il/trainer.h"

namespace hairl {

// A table of the final policy's episodes (deterministic, and for an option
// policy with options sampled), its success rate on a task with a goal, the
// demos' return and the best periodic evaluation, then the run's files.
std::string run_summary(const Trainer& trainer, const Trainer::Report& report);

}  // namespace hairl
