<launch>
  <!-- Trains a PPO expert on a task's true reward (no ROS master traffic:
       train_expert is a plain program; roslaunch only starts it). -->
  <arg name="task" default="hopper" doc="hopper | walker2d (config/expert_TASK.yaml)"/>
  <arg name="config" default="$(find hairl)/config/expert_$(arg task).yaml" doc="expert training configuration"/>
  <arg name="output" default="$(env HOME)/.ros/hairl/experts/$(arg task)" doc="folder for expert.pt, last.pt and metrics.csv"/>
  <arg name="seed" default="0" doc="seed of the whole run"/>
  <arg name="steps" default="3000000" doc="environment steps"/>
  <node name="train_expert" pkg="hairl" type="train_expert" output="screen" required="true"
        args="$(arg config) $(arg output) --models $(find hairl)/models --seed $(arg seed) --steps $(arg steps)"/>
</launch>
