# The policy's option or its lock changed (or an episode started): watch
# skills switch with `rostopic echo /policy_node/option`.
Header header        # the observation's header
uint64 episode
uint32 step
int32 previous       # -1 at an episode's first step
int32 option
bool locked          # the option is forced by ~set_option
