# PPO from scratch on a shaped learned reward's whole f (config/reward_ppo.yaml
# with reward_potential): g + gamma h(S') - h(S), the potential h learned
# with g included. On antgoal the progress reward is itself nearly a
# potential's difference, so h may hold what g leaves out.
base: ../../../../config/reward_ppo.yaml
reward_potential: true
