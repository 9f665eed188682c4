# H-AIRL with AIRL's transferable reward: config/hairl.yaml (its task
# sections included) with a state-only g(S, Z, Z') shaped by a potential,
# f = g + gamma h(S') - h(S) (AIRL's form for changed dynamics; reward.pt
# exports g). bench/transfer.sh learns one on Hopper and on antgoal.
base: hairl.yaml
discriminator:
  state_only: true  # g without A (config/hairl.yaml: false)
  shaped: true      # f = g + gamma h(S') - h(S) (config/hairl.yaml: false)
