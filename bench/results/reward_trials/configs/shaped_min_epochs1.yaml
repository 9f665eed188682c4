# Control for shaped_replay.yaml: config/hairl_shaped.yaml with at least
# one discriminator epoch per update and no replay.
base: ../../../../config/hairl_shaped.yaml
hopper:
  discriminator_min_epochs: 1
