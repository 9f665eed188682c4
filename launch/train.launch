<launch>
  <!-- Learns a policy and a reward from demonstration bags (H-AIRL by
       default, from the Hopper demos the package ships, recorded from its
       own expert). trainer_node simulates in-process, prints a final
       evaluation table with the paths of the checkpoint, the metrics CSV and
       the learning-curve PNG, and ends the launch. It also serves ~train,
       ~stop and ~evaluate, and publishes ~progress every iteration. -->
  <arg name="task" default="hopper" doc="hopper | walker2d | antpush | ant | patrol | hopper_heavy_torso (hopper with a torso twice as heavy) | antgoal | antgoal_disabled (antgoal with the back legs disabled)"/>
  <arg name="algo" default="hairl" doc="hairl | option_airl | hgail | option_gail | gail | airl | bc | hbc | ppo | option_ppo"/>
  <arg name="demos" default="$(find hairl)/data/demos/$(arg task).bag" doc="demonstration bags, separated by spaces (not used with a reward)"/>
  <arg name="reward" default="" doc="a run's learned reward (RUN/reward.pt) to train a fresh policy on, with algo ppo or option_ppo; no demos then"/>
  <arg name="seed" default="0" doc="seed of the whole run"/>
  <arg name="iterations" default="0" doc="learning iterations (4096 env steps each); 0: the config's (2000)"/>
  <arg name="output_root" default="$(optenv HOME /tmp)/hairl_runs" doc="where runs go when output is empty"/>
  <arg name="output" default="" doc="run folder; empty: OUTPUT_ROOT/TASK_ALGO_sSEED (an existing run there is refused: resume it)"/>
  <arg name="resume" default="" doc="a run folder to continue from its last checkpoint (its own settings; task, algo, demos, seed are ignored)"/>
  <arg name="config" default="$(find hairl)/config/hairl.yaml" doc="algorithm configuration"/>
  <arg name="eval_episodes" default="0" doc="episodes of the final evaluation; 0 = the config's final_episodes (20)"/>
  <arg name="exit_when_done" default="true" doc="end the launch when the run ends (false: keep serving ~train and ~evaluate)"/>
  <arg name="video" default="true" doc="film one deterministic episode of the final policy into OUTPUT/final.mp4, named in the final report"/>
  <arg name="workers" default="0" doc="rollout_worker nodes to start on this machine (more can join from other machines: rollout_workers.launch); the result does not change"/>
  <arg name="worker_timeout" default="60" doc="seconds a rollout may take on the workers before their unfinished slices run in trainer_node"/>

  <!-- Not required="true": at the run's end the node ends the launch
       itself (hairl/ros/launch_end.h), without roslaunch's red "REQUIRED
       process has died" that a clean exit would print. -->
  <node name="trainer_node" pkg="hairl" type="trainer_node" output="screen">
    <param name="config" value="$(arg config)"/>
    <param name="task" value="$(arg task)"/>
    <param name="algo" value="$(arg algo)"/>
    <param name="demos" value="$(arg demos)"/>
    <param name="reward" value="$(arg reward)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="iterations" value="$(arg iterations)"/>
    <param name="output_root" value="$(arg output_root)"/>
    <param name="output" value="$(arg output)"/>
    <param name="eval_episodes" value="$(arg eval_episodes)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
    <param name="final_video" value="$(arg video)"/>
    <param name="autostart" value="true"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="worker_timeout" value="$(arg worker_timeout)"/>
  </node>
  <include if="$(eval arg('workers') > 0)" file="$(find hairl)/launch/rollout_workers.launch">
    <arg name="count" value="$(arg workers)"/>
  </include>
</launch>
