<!-- AntGoal: the ant of ant_maze.xml alone on the floor, walking to goals:
     the locomotion skill that AntPush's composed expert steers through the
     maze (src/sim/tasks/antgoal.cpp). -->
<mujoco model="antgoal">
  <include file="ant_maze.xml"/>
  <!-- userdata[0]: the index of the current goal; [1 + 2k, 2 + 2k]: goal k's
       x and y, drawn at reset (kGoals = 40). -->
  <size nuserdata="81"/>
</mujoco>
