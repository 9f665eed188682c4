<!-- AntPush (the H-AIRL authors' AntPush-v0, HIRO's Push maze): the ant of
     ant_maze.xml in the Push map at scaling 8, built as maze_env.py builds it.
     Map rows i (top to bottom) and columns j sit at (j * 8 - 16, i * 8 - 8), so
     the robot starts at the origin: walls (8 x 8 x 4 boxes, named block_i_j as
     the Python names them), free cells at (-8, 0), (-8, 8), (8, 8) and
     (0, 16), and the movable block (slide joints in x and y, unlimited,
     mass 0.0002) at (0, 8), between the robot and the goal (0, 19).
     test/unit/test_antpush.cpp checks the compiled model against the Python's
     construction. -->
<mujoco model="antpush">
  <include file="ant_maze.xml"/>
  <!-- userdata[0]: the sub-goal index (the reward's current_goal); [1]: t. -->
  <size nuserdata="2"/>
  <worldbody>
    <geom name="block_0_0" type="box" pos="-16 -8 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_0_1" type="box" pos="-8 -8 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_0_2" type="box" pos="0 -8 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_0_3" type="box" pos="8 -8 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_0_4" type="box" pos="16 -8 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_1_0" type="box" pos="-16 0 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_1_3" type="box" pos="8 0 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_1_4" type="box" pos="16 0 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_2_0" type="box" pos="-16 8 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <body name="movable_2_2" pos="0 8 2">
      <geom name="block_2_2" type="box" size="4 4 2" mass="0.0002" contype="1" conaffinity="1" rgba="0.9 0.1 0.1 1"/>
      <joint name="movable_x_2_2" type="slide" axis="1 0 0" armature="0" damping="0" limited="false" range="-8 8" margin="0.01"/>
      <joint name="movable_y_2_2" type="slide" axis="0 1 0" armature="0" damping="0" limited="false" range="-8 8" margin="0.01"/>
    </body>
    <geom name="block_2_4" type="box" pos="16 8 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_3_0" type="box" pos="-16 16 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_3_1" type="box" pos="-8 16 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_3_3" type="box" pos="8 16 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_3_4" type="box" pos="16 16 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_4_0" type="box" pos="-16 24 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_4_1" type="box" pos="-8 24 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_4_2" type="box" pos="0 24 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_4_3" type="box" pos="8 24 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
    <geom name="block_4_4" type="box" pos="16 24 2" size="4 4 2" contype="1" conaffinity="1" rgba="0.4 0.4 0.4 1"/>
  </worldbody>
</mujoco>
