# policy_node parameters (loaded into ~ by launch/deploy.launch).
seed: 0               # the stochastic mode's random stream
deterministic: true   # true: argmax option and mean action; false: sample both
locked_option: -1     # force the low level to this option; -1: the high level chooses
threads: 1            # LibTorch threads (batch-1 inference: 1 is fastest)
task: ""              # refuse checkpoints of other tasks; "" takes the first checkpoint's
