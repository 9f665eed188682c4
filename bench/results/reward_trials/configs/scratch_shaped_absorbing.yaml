# Reward trial: a reward learned without the warm start, so that the
# discriminator sees a fresh policy's standing and falling, in the forms
# that have no survival bias: AIRL's logit (f - log pi, of either sign),
# an absorbing state's learned reward for a fall, and no accuracy gate, so
# that D keeps training while the policy falls. The shaped, state-only f
# of config/hairl_shaped.yaml. config/hairl.yaml's settings elsewhere.
bc_pretrain_epochs: 0
airl_reward: logit
absorbing: true
discriminator_max_accuracy: 1.0
discriminator:
  state_only: true
  shaped: true
