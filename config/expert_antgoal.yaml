# PPO on AntGoal: the goal-directed locomotion skill of AntPush's composed
# expert (bench/antpush_expert.sh; train_expert resumes from state.pt).
task: antgoal             # the open-field ant walking to goals
seed: 0                   # fixes the whole run
total_steps: 10000000     # environment steps
eval_every: 20            # iterations between deterministic evaluations (and state.pt)
eval_episodes: 10         # episodes per evaluation (and in the final report)
threads: auto             # auto (every core) or N: the rollout slices (ppo.slice_envs) side by side; results do not depend on it (each update stays on one LibTorch thread: nn/threads.h)

policy:
  kind: flat              # one MLP Gaussian policy and a value critic
  actor_hidden: [128, 128]
  critic_hidden: [128, 128]
  activation: tanh        # relu | tanh
  log_std: parameter      # one learned log-std vector, as usual for PPO
  log_std_init: -0.5      # std 0.6: the actions are clipped to [-1, 1]
  log_std_min: -1.6       # sigma >= 0.2: a free log-std collapsed to ~0.04 by 6 M steps (entropy -14), and PPO's KL per update grew to 0.13 with 62 % of samples clipped while the returns fell
  log_std_max: 2.0

ppo:
  envs: 16                # 16 x 256 = 4096 steps per iteration
  slice_envs: 4           # environments per rollout slice: its own thread and random stream; results depend on it, not on threads (envs / slice_envs: the most threads a rollout uses)
  steps: 256
  epochs: 10
  minibatch: 256
  gamma: 0.99
  lambda: 0.95            # GAE
  clip: 0.2
  lr_low: 3.0e-4          # the policy (a flat policy has no high level)
  lr_critic: 3.0e-4
  lr_schedule: linear     # linear (to 0 at the end) | constant
  max_grad_norm: 0.5
  target_kl: 0.04         # stop an update's epochs past this KL (the same run's late updates reached 0.13)
  normalize_observations: true
  normalize_rewards: true # scale by the running std of discounted returns
  clip_actions: true      # the simulator receives actions clipped to [-1, 1]
