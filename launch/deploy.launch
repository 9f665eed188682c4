<launch>
  <!-- A trained policy driving the simulator: sim_node + policy_node. -->
  <arg name="task" default="hopper" doc="task to simulate: hopper | walker2d | ant | antpush | antgoal | hopper_heavy_torso, antgoal_disabled (variants with no expert of their own: give a hopper or antgoal checkpoint)"/>
  <arg name="checkpoint" default="$(find hairl)/data/experts/$(arg task).pt" doc="policy checkpoint to deploy"/>
  <arg name="mode" default="lockstep" doc="lockstep (the simulator waits for each action) or realtime"/>
  <arg name="real_time_factor" default="1.0" doc="realtime mode: simulated seconds per wall second; 0 = as fast as possible"/>
  <arg name="deterministic" default="true" doc="argmax option and mean action (false: sample)"/>
  <arg name="seed" default="0" doc="seed of the simulator's episodes and the policy's sampling"/>
  <arg name="use_sim_time" default="true" doc="publish /clock from the simulation and let every node follow it"/>
  <arg name="rviz" default="false" doc="open RViz (config/hairl.rviz: the robot in its option's colour)"/>

  <include file="$(find hairl)/launch/sim.launch">
    <arg name="task" value="$(arg task)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="use_sim_time" value="$(arg use_sim_time)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
  <node name="policy_node" pkg="hairl" type="policy_node" output="screen" required="true">
    <rosparam command="load" file="$(find hairl)/config/policy.yaml"/>
    <param name="checkpoint" value="$(arg checkpoint)"/>
    <param name="deterministic" value="$(arg deterministic)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="task" value="$(arg task)"/>
  </node>
</launch>
