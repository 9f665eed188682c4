# Reward trial for transfer: config/hairl_shaped.yaml with the
# discriminator's replay of earlier policies' samples (50,000 of them, a
# uniform sample of every step so far) and at least one epoch per update,
# so that the reward keeps scoring standing low after the policy has left
# it (seed 2's source froze its discriminator from iteration ~250 and PPO
# on its g stood).
base: ../../../../config/hairl_shaped.yaml
hopper:
  discriminator_replay: 50000
  discriminator_min_epochs: 1
