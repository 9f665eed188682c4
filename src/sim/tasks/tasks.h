// The factories of the tasks in this folder, gathered by make_task().
#pragma once

#include <memory>

#include "hairl/sim/task.h"

namespace hairl {

std::unique_ptr<Task> make_hopper(const TaskOptions& options);
// Hopper with a torso twice as heavy (models/hopper_heavy_torso.xml), for
// rewards and policies moved to changed dynamics.
std::unique_ptr<Task> make_hopper_heavy_torso(const TaskOptions& options);
std::unique_ptr<Task> make_walker2d(const TaskOptions& options);
std::unique_ptr<Task> make_ant(const TaskOptions& options);
std::unique_ptr<Task> make_antgoal(const TaskOptions& options);
// AntGoal with AIRL's disabled ant (models/antgoal_disabled.xml: the back
// legs half as long, their motors' gear 1), for rewards and policies
// learned on antgoal.
std::unique_ptr<Task> make_antgoal_disabled(const TaskOptions& options);
std::unique_ptr<Task> make_antpush(const TaskOptions& options);
std::unique_ptr<Task> make_patrol(const TaskOptions& options);

}  // namespace hairl
