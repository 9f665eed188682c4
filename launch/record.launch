<launch>
  <!-- Records expert demonstrations: sim_node + policy_node (the shipped
       expert by default) + demo_recorder. Ends when `episodes` whole
       episodes are in the bag; Ctrl-C keeps every finished one. Any other
       controller publishing on `action` can replace the policy (policy:=false). -->
  <arg name="task" default="hopper" doc="task to simulate: hopper | walker2d | ant | antpush | antgoal | hopper_heavy_torso, antgoal_disabled (variants with no expert of their own: give a hopper or antgoal checkpoint)"/>
  <arg name="bag" default="$(env HOME)/hairl_demos_$(arg task).bag" doc="bag to write (PATH.active while recording)"/>
  <arg name="episodes" default="10" doc="whole episodes to record; 0 records until stopped"/>
  <arg name="policy" default="true" doc="drive the robot with policy_node (false: bring your own controller)"/>
  <arg name="checkpoint" default="$(find hairl)/data/experts/$(arg task).pt" doc="the demonstrator's checkpoint"/>
  <arg name="deterministic" default="true" doc="the demonstrator's mean action (false: sample)"/>
  <arg name="mode" default="lockstep" doc="lockstep or realtime"/>
  <arg name="seed" default="0" doc="seed of the episodes and of the policy's sampling"/>
  <arg name="use_sim_time" default="true" doc="publish /clock from the simulation"/>
  <arg name="exit_when_done" default="true" doc="end the launch when the recording ends (false: keep the simulator and policy running)"/>

  <include file="$(find hairl)/launch/sim.launch">
    <arg name="task" value="$(arg task)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="use_sim_time" value="$(arg use_sim_time)"/>
  </include>
  <node if="$(arg policy)" name="policy_node" pkg="hairl" type="policy_node" output="screen">
    <rosparam command="load" file="$(find hairl)/config/policy.yaml"/>
    <param name="checkpoint" value="$(arg checkpoint)"/>
    <param name="deterministic" value="$(arg deterministic)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="task" value="$(arg task)"/>
  </node>
  <node name="demo_recorder" pkg="hairl" type="demo_recorder" output="screen">
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
    <param name="bag" value="$(arg bag)"/>
    <param name="episodes" value="$(arg episodes)"/>
    <param name="source" value="$(arg checkpoint)"/>
  </node>
</launch>
