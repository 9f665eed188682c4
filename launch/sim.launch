<launch>
  <arg name="task" default="hopper" doc="task to simulate: hopper | walker2d | ant | antpush | antgoal | hopper_heavy_torso | antgoal_disabled"/>
  <arg name="mode" default="lockstep" doc="lockstep (one step per action) or realtime (own clock)"/>
  <arg name="real_time_factor" default="1.0" doc="realtime mode: simulated seconds per wall second; 0 = as fast as possible"/>
  <arg name="seed" default="0" doc="seed of the episodes' random starts"/>
  <arg name="use_sim_time" default="true" doc="publish /clock from the simulation and let every node follow it"/>
  <arg name="rviz" default="false" doc="open RViz (config/hairl.rviz: the scene's markers, following the robot, coloured by the running option)"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node name="sim_node" pkg="hairl" type="sim_node" output="screen" required="true">
    <rosparam command="load" file="$(find hairl)/config/$(arg task).yaml"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(find hairl)/config/hairl.rviz"/>
</launch>
