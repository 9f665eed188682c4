<!-- Patrol: a point mass on a rail, pushed by one motor. The synthetic task
     of hairl's option tests: its scripted expert patrols between x = -1 and
     x = +1, two sub-behaviours (go right, go left) with known switches. -->
<mujoco model="patrol">
  <option timestep="0.02"/>
  <worldbody>
    <body name="point">
      <joint name="x" type="slide" axis="1 0 0" damping="0.5" limited="false"/>
      <geom type="sphere" size="0.05" mass="1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="push" joint="x" gear="4" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
