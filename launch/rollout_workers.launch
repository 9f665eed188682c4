<launch>
  <!-- COUNT rollout_worker nodes on this machine, for the trainer_node on
       the same ROS master (ROS_MASTER_URI): each rolls out one slice of the
       environment batch at a time, so start one per core. On another
       machine: ROS_MASTER_URI=http://TRAINER:11311 ROS_IP=THIS_MACHINE
       roslaunch hairl rollout_workers.launch count:=CORES prefix:=HOST -->
  <arg name="count" default="1" doc="worker nodes to start"/>
  <arg name="prefix" default="rollout_worker" doc="node names: PREFIX_COUNT ... PREFIX_1 (unique per machine)"/>
  <arg name="models" default="$(find hairl)/models" doc="the MuJoCo models (the same package version as the trainer's)"/>
  <node name="$(arg prefix)_$(arg count)" pkg="hairl" type="rollout_worker" output="screen">
    <param name="models" value="$(arg models)"/>
  </node>
  <!-- One node per level: roslaunch has no loop. -->
  <include if="$(eval arg('count') > 1)" file="$(find hairl)/launch/rollout_workers.launch">
    <arg name="count" value="$(eval arg('count') - 1)"/>
    <arg name="prefix" value="$(arg prefix)"/>
    <arg name="models" value="$(arg models)"/>
  </include>
</launch>
