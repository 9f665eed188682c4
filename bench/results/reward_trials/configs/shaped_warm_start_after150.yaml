# Reward trial for transfer: config/hairl_shaped.yaml with config/hairl.yaml's
# warm start back on Hopper, after 150 iterations from scratch. Without a
# warm start the discriminator sees the fresh policy stand and scores that
# below the expert, but the policy has to leave standing by itself (seed 1's
# sources never did in 600 iterations); warm-started at once, the
# discriminator never sees standing and its reward pays it above the
# expert's gait.
base: ../../../../config/hairl_shaped.yaml
hopper:
  bc_pretrain_epochs: 20
  bc_pretrain_after: 150
