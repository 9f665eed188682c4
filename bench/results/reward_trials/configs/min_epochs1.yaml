# Imitation trial (the authors' Hopper demos): config/hairl.yaml with at
# least one discriminator epoch per update and nothing else changed, the
# control of configs/replay_min_epochs1.yaml: which of its two settings
# keeps the late imitation.
base: ../../../../config/hairl.yaml
hopper:
  discriminator_min_epochs: 1
