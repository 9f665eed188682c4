# AntPush trial: config/hairl.yaml (its antpush: section included) with
# AIRL's shaped discriminator, f = g + gamma h(S') - h(S).
discriminator:
  shaped: true
