# Reward trial for transfer: config/hairl.yaml without the behaviour-cloning
# warm start on Hopper, for the GAIL source (the shaped f is AIRL's only;
# configs/shaped_no_warm_start.yaml is the AIRL sources').
base: ../../../../config/hairl.yaml
hopper:
  bc_pretrain_epochs: 0
