# Reward trial for transfer: the delayed warm start of
# shaped_warm_start_after150.yaml (whose policy hopped once cloned, but
# whose reward forgot the standing it had seen) with the discriminator's
# replay of earlier policies' samples (50,000, a uniform sample of every
# step so far).
base: shaped_warm_start_after150.yaml
hopper:
  discriminator_replay: 50000
