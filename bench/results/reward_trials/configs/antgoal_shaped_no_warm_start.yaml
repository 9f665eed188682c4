# Reward trial for the ant's transfer: config/hairl_shaped.yaml on antgoal
# without the behaviour-cloning warm start, Hopper's lever: a warm-started
# discriminator never sees the fresh ant stand, and PPO from scratch on the
# warm-started rewards ends below a standing ant in antgoal_disabled.
base: ../../../../config/hairl_shaped.yaml
antgoal:
  bc_pretrain_epochs: 0
