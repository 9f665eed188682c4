base: ../../../config/expert_hopper.yaml
task: hopper_heavy_torso
