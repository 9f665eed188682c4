# The policy's option or its lock changed (or an episode started, or
# ~load_checkpoint swapped the policy): watch
# skills switch with `rostopic echo /policy_node/option`.
Header header        # the observation's header
uint64 episode
uint32 step
int32 previous       # -1 at an episode's first step
int32 option         # -1 after a swap, until the new policy's first step (unless locked)
bool locked          # the option is forced by ~set_option
