<!-- A 1-D point mass on a rail, for fast learning tests. -->
<mujoco model="point_mass">
  <option timestep="0.02"/>
  <worldbody>
    <body name="point">
      <joint name="x" type="slide" axis="1 0 0" damping="0.5" limited="false"/>
      <geom type="sphere" size="0.05" mass="1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="push" joint="x" gear="2" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
