base: ../../../config/expert_antgoal.yaml
task: antgoal_disabled
