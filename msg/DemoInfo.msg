# What a demonstration bag holds, written once at the start of a recording
# on the `demo_info` topic.
Header header
string task              # as sim_node's ~get_info reports it
uint32 observation_dim
uint32 action_dim
float64 dt
string source            # who demonstrated: a checkpoint path, "teleop", an imported file
