# Trial: config/hairl_shaped.yaml (the shaped, state-only g) with an
# antgoal section taking AntPush's imitation settings (the same ant): the
# logit at tau 0.01 and tau_H 0 (nearly f alone), absorbing states, half
# the rollouts on the argmax option. Without them the run lost its warm
# start (evaluations 403-453 at iterations 5-20, 133-193 from 35 on).
discriminator:
  state_only: true
  shaped: true
antgoal:
  airl_reward: logit
  airl_temperature: 0.01
  airl_option_temperature: 0
  absorbing: true
  argmax_option_envs: 4
