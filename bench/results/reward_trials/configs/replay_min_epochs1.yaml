# Imitation trial (the authors' Hopper demos): config/hairl.yaml with the
# discriminator's replay of earlier policies' samples (50,000, a uniform
# sample of every step so far) and at least one epoch per update. On the
# shipped demos the same two settings on config/hairl_shaped.yaml took
# seed 2's source from 890.7 to 3,287.7.
base: ../../../../config/hairl.yaml
hopper:
  discriminator_replay: 50000
  discriminator_min_epochs: 1
