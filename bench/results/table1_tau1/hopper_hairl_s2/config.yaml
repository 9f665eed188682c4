task: "hopper"
algo: "hairl"
seed: 2
iterations: 2000
demo_steps: 1000
e_step: "viterbi"
il_weight: 1
di_weight: 0.0001
di_entropy: 0.0001
airl_reward: "d"
airl_temperature: 1
airl_option_temperature: 1
absorbing: false
log_std_max_drop: 1
discriminator_every: 3
discriminator_epochs: 10
discriminator_max_accuracy: 0.80000000000000004
discriminator_minibatch: 256
discriminator_lr: 0.001
discriminator_weight_decay: 3.0000000000000001e-05
gradient_penalty: 10
posterior_epochs: 1
posterior_lr: 0.001
bc_epochs: 10
bc_minibatch: 256
bc_lr: 0.001
bc_pretrain_epochs: 20
eval_every: 5
eval_episodes: 8
final_episodes: 20
checkpoint_every: 10
threads: 1
policy:
  kind: "option"
  options: 4
  embedding: 40
  heads: 1
  feed_forward: 50
  dropout: 0
  actor_hidden: [64, 64]
  critic_hidden: [64, 64]
  activation: "relu"
  log_std: "state"
  log_std_init: -0.5
  log_std_min: -20
  log_std_max: -1
  mean_limit: 10
ppo:
  envs: 8
  steps: 512
  epochs: 10
  minibatch: 256
  gamma: 0.98999999999999999
  lambda: 0.94999999999999996
  clip: 0.20000000000000001
  lr_high: 0.0001
  lr_low: 0.0001
  lr_critic: 0.0001
  lr_schedule: "linear"
  adam_eps: 1.0000000000000001e-05
  entropy_high: 0
  entropy_low: 0
  max_grad_norm: 0.5
  value_clip: 0
  target_kl: 0
  normalize_observations: true
  normalize_rewards: true
  clip_actions: true
discriminator:
  hidden: [256, 256]
  activation: "relu"
posterior:
  hidden: 64
  layers: 2
