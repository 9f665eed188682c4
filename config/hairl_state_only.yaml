# H-AIRL with a state-only reward: config/hairl.yaml's settings for every
# key not named here, with f(S, Z, Z') that does not see the action (AIRL's
# state-only reward is the one that transfers to changed dynamics in its
# experiments; bench/transfer.sh learns one on Hopper). The policy's
# reward keeps its -tau log pi term, which f no longer absorbs.
discriminator:
  state_only: true  # f(S, Z, Z') without A (config/hairl.yaml: false)
