# Learning a reward to reuse (bench/transfer.sh's sources; the AIRL ones
# add AIRL's shaped, state-only f: config/hairl_shaped.yaml): config/hairl.yaml
# (its task sections included) with what a reward for other dynamics needs.
base: hairl.yaml
hopper:
  # No behaviour-cloning warm start (config/hairl.yaml: 20 epochs). A
  # warm-started policy hops from its first iteration, so its discriminator
  # never sees a hopper that stands, and its reward pays standing above the
  # expert's gait: PPO from scratch on it stands, in the changed dynamics
  # too (hopper_heavy_torso: 977, the shaped g). From scratch the policy
  # stands first (d pays for staying up), the discriminator learns that
  # posture is not the expert's, and then the policy hops: seed 0's shaped
  # g pays the demos 0.16 a step and standing 0.094 (warm-started: 0.431
  # and 0.508), and PPO on it hops in hopper_heavy_torso (3,299.6 after 750
  # iterations). Seed 1's policy never left standing, and PPO on its g hops
  # there too (3,605.0; bench/results/README.md, "The learned reward as a
  # product"): the reward needs the standing seen, the policy does not.
  bc_pretrain_epochs: 0
