# Trial on the authors' Hopper demos and the second expert's: config/hairl.yaml
# with half the rollouts on the argmax option, as AntPush's section.
base: ../../../../config/hairl.yaml
hopper:
  argmax_option_envs: 4
