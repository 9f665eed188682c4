<!-- AntGoal with a disabled ant, AIRL's changed dynamics (Fu et al. 2018,
     "disabled ant"; inverse_rl's angry_ant_crippled): antgoal.xml's ant
     (ant_maze.xml, copied here) with both back legs half as long (thigh
     0.1, ankle 0.2; drawn red) and their four motors' gear 1 instead of 150,
     so the ant must walk on its front legs. Nothing else differs
     (test/unit/sim/test_models.cpp checks it). -->
<mujoco model="antgoal_disabled">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option integrator="RK4" timestep="0.02"/>
  <default>
    <joint armature="1" damping="1" limited="true"/>
    <geom conaffinity="0" condim="3" density="5.0" friction="1 0.5 0.5" margin="0.01" rgba="0.8 0.6 0.4 1" solimp=".995 .995 .01" solref=".02 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="150"/>
    <default class="leg">
      <geom type="capsule" size="0.08"/>
      <joint type="hinge"/>
    </default>
  </default>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="1 1 1" rgb2="0 0 0" width="100" height="100"/>
  </asset>
  <worldbody>
    <light cutoff="100" diffuse="1 1 1" dir="0 0 -1.3" directional="true" exponent="1" pos="0 0 1.3" specular=".1 .1 .1"/>
    <geom name="floor" type="plane" size="40 40 40" conaffinity="1" condim="3" rgba="0.8 0.9 0.8 1"/>
    <body name="torso" pos="0 0 0.75">
      <geom name="torso_geom" type="sphere" size="0.25"/>
      <joint name="root" type="free" armature="0" damping="0" limited="false" margin="0.01"/>
      <body name="front_left_leg" childclass="leg">
        <geom name="aux_1_geom" fromto="0 0 0 0.2 0.2 0"/>
        <body name="aux_1" pos="0.2 0.2 0">
          <joint name="hip_1" axis="0 0 1" range="-30 30"/>
          <geom name="left_leg_geom" fromto="0 0 0 0.2 0.2 0"/>
          <body name="front_left_foot" pos="0.2 0.2 0">
            <joint name="ankle_1" axis="-1 1 0" range="30 70"/>
            <geom name="left_ankle_geom" fromto="0 0 0 0.4 0.4 0"/>
          </body>
        </body>
      </body>
      <body name="front_right_leg" childclass="leg">
        <geom name="aux_2_geom" fromto="0 0 0 -0.2 0.2 0"/>
        <body name="aux_2" pos="-0.2 0.2 0">
          <joint name="hip_2" axis="0 0 1" range="-30 30"/>
          <geom name="right_leg_geom" fromto="0 0 0 -0.2 0.2 0"/>
          <body name="front_right_foot" pos="-0.2 0.2 0">
            <joint name="ankle_2" axis="1 1 0" range="-70 -30"/>
            <geom name="right_ankle_geom" fromto="0 0 0 -0.4 0.4 0"/>
          </body>
        </body>
      </body>
      <body name="back_leg" childclass="leg">
        <geom name="aux_3_geom" fromto="0 0 0 -0.2 -0.2 0"/>
        <body name="aux_3" pos="-0.2 -0.2 0">
          <joint name="hip_3" axis="0 0 1" range="-30 30"/>
          <geom name="back_leg_geom" fromto="0 0 0 -0.1 -0.1 0" rgba="0.8 0.3 0.3 1"/>
          <body name="back_left_foot" pos="-0.1 -0.1 0">
            <joint name="ankle_3" axis="-1 1 0" range="-70 -30"/>
            <geom name="third_ankle_geom" fromto="0 0 0 -0.2 -0.2 0" rgba="0.8 0.3 0.3 1"/>
          </body>
        </body>
      </body>
      <body name="right_back_leg" childclass="leg">
        <geom name="aux_4_geom" fromto="0 0 0 0.2 -0.2 0"/>
        <body name="aux_4" pos="0.2 -0.2 0">
          <joint name="hip_4" axis="0 0 1" range="-30 30"/>
          <geom name="rightback_leg_geom" fromto="0 0 0 0.1 -0.1 0" rgba="0.8 0.3 0.3 1"/>
          <body name="back_right_foot" pos="0.1 -0.1 0">
            <joint name="ankle_4" axis="1 1 0" range="30 70"/>
            <geom name="fourth_ankle_geom" fromto="0 0 0 0.2 -0.2 0" rgba="0.8 0.3 0.3 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <!-- The authors' actuator order: the action vector's layout. -->
    <motor name="hip_4_motor" joint="hip_4" gear="1"/>
    <motor name="ankle_4_motor" joint="ankle_4" gear="1"/>
    <motor name="hip_1_motor" joint="hip_1"/>
    <motor name="ankle_1_motor" joint="ankle_1"/>
    <motor name="hip_2_motor" joint="hip_2"/>
    <motor name="ankle_2_motor" joint="ankle_2"/>
    <motor name="hip_3_motor" joint="hip_3" gear="1"/>
    <motor name="ankle_3_motor" joint="ankle_3" gear="1"/>
  </actuator>
  <!-- As antgoal.xml: the goal index and the goals, drawn at reset. -->
  <size nuserdata="81"/>
</mujoco>
