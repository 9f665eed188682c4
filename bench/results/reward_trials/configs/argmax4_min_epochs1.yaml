# Trial against the late collapse on demos recorded elsewhere:
# config/hairl.yaml with half the rollouts on the argmax option and one
# discriminator epoch in every update, so that the accuracy gate cannot
# freeze f for the rest of the run (the authors' seed 1 collapsed on a
# frozen f with argmax_option_envs 4 alone).
base: ../../../../config/hairl.yaml
hopper:
  argmax_option_envs: 4
  discriminator_min_epochs: 1
