# PPO expert on Hopper's true reward (train_expert, launch/train_expert.launch).
task: hopper              # hopper | walker2d | ant | antgoal | antpush | patrol | hopper_heavy_torso | antgoal_disabled
seed: 0                   # fixes the whole run
total_steps: 3000000      # environment steps
eval_every: 10            # iterations between deterministic evaluations
eval_episodes: 10         # episodes per evaluation (and in the final report)
threads: auto             # auto (every core) or N: the rollout slices (ppo.slice_envs) side by side; results do not depend on it (each update stays on one LibTorch thread: nn/threads.h)

policy:
  kind: flat              # one MLP Gaussian policy and a value critic
  actor_hidden: [64, 64]
  critic_hidden: [64, 64]
  activation: tanh        # relu | tanh
  log_std: parameter      # one learned log-std vector, as usual for PPO
  log_std_init: 0.0
  log_std_min: -20.0
  log_std_max: 2.0

ppo:
  envs: 8                 # 8 x 512 = 4096 steps per iteration
  slice_envs: 4           # environments per rollout slice: its own thread and random stream; results depend on it, not on threads (envs / slice_envs: the most threads a rollout uses)
  steps: 512
  epochs: 10
  minibatch: 256
  gamma: 0.99
  lambda: 0.95            # GAE
  clip: 0.2
  lr_low: 3.0e-4          # the policy (a flat policy has no high level)
  lr_critic: 3.0e-4
  lr_schedule: linear     # linear (to 0 at the end) | constant
  max_grad_norm: 0.5
  normalize_observations: true
  normalize_rewards: true # scale by the running std of discounted returns
  clip_actions: true      # the simulator receives actions clipped to [-1, 1]
