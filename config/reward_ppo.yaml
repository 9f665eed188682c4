# PPO from scratch on a learned reward (algo option_ppo or ppo with
# `reward: RUN/reward.pt`): config/hairl.yaml's settings for every key not
# named here. Those are tuned for imitation from a behaviour-cloning warm
# start (a small std bound, slow learning rates); a fresh policy explores
# from a wide std at the expert's learning rate (config/expert_hopper.yaml).
algo: option_ppo
iterations: 750           # 3.07 M steps, the expert's budget on the true reward
log_std_max_drop: 0.0     # no exploration schedule: PPO learns the std
policy:
  log_std: parameter      # one learned log-std vector, as the experts'
  log_std_init: 0.0
  log_std_max: 2.0
ppo:
  lr_high: 3.0e-4
  lr_low: 3.0e-4
  lr_critic: 3.0e-4
