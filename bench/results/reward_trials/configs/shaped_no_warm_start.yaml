# Reward trial for transfer: config/hairl_shaped.yaml (AIRL's shaped,
# state-only g) without the behaviour-cloning warm start, so that the
# discriminator sees the standing a fresh policy does (d pays for staying
# up) and scores it below the expert before the policy learns to hop; PPO
# from scratch on the warm-started runs' g stands, in a posture their
# discriminators never saw.
base: ../../../../config/hairl_shaped.yaml
hopper:
  bc_pretrain_epochs: 0
