# One environment step as the simulator saw it.
Header header            # stamp: simulation time, monotonic across episodes, never zero
uint64 episode           # episode id: 1 for the first episode, +1 per reset
uint32 step              # step index in the episode; 0 is the state after reset
float64 episode_time     # simulated seconds since the episode started
float64[] observation    # the task's observation vector (see ~get_info)
float64 reward           # reward of the step that led here; 0 at step 0
bool terminated          # the task ended the episode (a fall): no bootstrap
bool truncated           # the time limit ended the episode
