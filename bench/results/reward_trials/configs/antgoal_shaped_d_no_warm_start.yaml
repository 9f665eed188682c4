# Reward trial for the ant's transfer: config/hairl_shaped.yaml on antgoal
# with Hopper's reward source settings: no warm start, and config/hairl.yaml's
# positive reward d (tau 0.1, tau_H 1, no absorbing states) instead of the
# antgoal section's logit, under which a fresh ant falls at once
# (antgoal_shaped_no_warm_start_s0: 1.5). With d the fresh ant stays up, so
# that its discriminator sees it stand, as Hopper's seed 1 did.
base: ../../../../config/hairl_shaped.yaml
antgoal:
  bc_pretrain_epochs: 0
  airl_reward: d
  airl_temperature: 0.1
  airl_option_temperature: 1.0
  absorbing: false
  argmax_option_envs: 0
