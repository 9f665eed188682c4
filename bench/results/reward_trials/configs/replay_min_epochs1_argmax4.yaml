# Imitation trial (the authors' Hopper demos): configs/replay_min_epochs1.yaml
# with half the rollouts on the argmax option, as
# configs/argmax4_min_epochs1.yaml. Each of the two held the goal on a seed
# where the other failed (the last 250 iterations' median against the best,
# seed 0: 97.8 % with the argmax envs, 86.4 % with the replay; seed 1:
# 75.4 % and 95.4 %).
base: replay_min_epochs1.yaml
hopper:
  argmax_option_envs: 4
