// What AntPush and AntGoal share: the H-AIRL authors' ant (ant.py) and the
// arithmetic of their reward (ant_maze_env.py), in one place.
#pragma once

#include <mujoco/mujoco.h>

#include "hairl/core/random.h"

namespace hairl::maze_ant {

constexpr int kQpos = 15,
              kQvel = 14;  // the ant's own dofs (a free joint first)
constexpr int kActions = 8;

// ant.py's reset_model on the ant's own dofs: qpos + U(-0.1, 0.1),
// qvel + 0.1 N(0, 1); anything after them (AntPush's block) stays at rest.
void randomize(mjData& data, Rng& rng);

// np.linalg.norm of the (x, y) offset: sqrt(dx * dx + dy * dy).
double planar_distance(const double* xy, const double* goal);

// np.square(a).sum() of the 8 actions, in numpy's pairwise order.
double action_squared(const double* action);

// The ant's state is finite and its torso's z inside (low, high).
bool upright(const mjData& data, double low, double high);

}  // namespace hairl::maze_ant
