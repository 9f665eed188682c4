# train_tiny.yaml in four rollout slices, for the rollout workers' test.
task: hopper
algo: hairl
seed: 0
iterations: 4
demo_steps: 1000
discriminator_every: 2
discriminator_epochs: 2
discriminator_minibatch: 128
eval_every: 2
eval_episodes: 2
checkpoint_every: 2
policy:
  options: 4
ppo:
  envs: 4
  slice_envs: 1
  steps: 64
  epochs: 2
  minibatch: 128
discriminator:
  hidden: [64, 64]
posterior:
  hidden: 16
  layers: 1
