# H-AIRL with AIRL's transferable reward: config/reward_source.yaml (a
# reward to reuse: config/hairl.yaml and its task sections, without the
# warm start on Hopper) with a state-only g(S, Z, Z') shaped by a
# potential, f = g + gamma h(S') - h(S) (AIRL's form for changed dynamics;
# reward.pt exports g). bench/transfer.sh learns one on Hopper and on
# antgoal.
base: reward_source.yaml
discriminator:
  state_only: true  # g without A (config/hairl.yaml: false)
  shaped: true      # f = g + gamma h(S') - h(S) (config/hairl.yaml: false)
