<mujoco model="two_fingers">
  <!-- A small hand for the MJCF import's tests: an arm welded to the world, a palm on two
       wrist hinges, two metacarpals welded to it, a two-hinge MCP and a PIP on one finger,
       one hinge on the other. Meshes are inline and off-centre, so that MuJoCo re-centres
       and turns them; one default class sets the finger joints' damping and range. -->
  <compiler angle="radian"/>
  <option gravity="0 0 -9.81"/>
  <default>
    <default class="finger">
      <joint limited="true" range="nan 1.5" damping="0.05" armature="0.0001"/>
      <site size="0.001"/>
    </default>
  </default>
  <asset>
    <mesh name="arm" vertex="0 0 0  0.03 0 0  0 0.2 0  0.03 0.2 0  0 0 0.03  0.03 0 0.03  0 0.2 0.03  0.03 0.2 0.035"/>
    <mesh name="palm" vertex="0.01 0.01 0  0.05 0.01 0  0.01 0.06 0  0.05 0.07 0  0.01 0.01 0.02  0.05 0.01 0.02  0.01 0.06 0.02  0.06 0.07 0.025"/>
    <mesh name="bone" vertex="-0.005 0 -0.005  0.005 0 -0.005  -0.005 0.03 -0.005  0.005 0.03 -0.004  -0.005 0 0.005  0.005 0 0.005  -0.005 0.03 0.005  0.006 0.031 0.006"/>
    <mesh name="tip" vertex="-0.004 0 -0.004  0.004 0 -0.004  -0.003 0.02 -0.003  0.003 0.02 -0.003  -0.004 0 0.004  0.004 0 0.004  -0.003 0.02 0.003  0.003 0.024 0.003"/>
  </asset>
  <worldbody>
    <body name="arm" pos="0 0 1">
      <geom type="mesh" mesh="arm"/>
      <site name="arm_origin" pos="0.015 0.05 0.04"/>
      <site name="arm_origin2" pos="0.015 0.06 -0.005"/>
      <body name="palm" pos="0.005 0.2 0.005" quat="0.7071067811865476 0 0 0.7071067811865476">
        <joint name="wrist_deviation" axis="0 0 1" range="-0.2 0.4" limited="true"/>
        <joint name="wrist_flexion" axis="1 0 0" range="-0.8 0.8" limited="true"/>
        <geom type="mesh" mesh="palm"/>
        <site name="palm_via" pos="0.03 0.03 0.025"/>
        <body name="mc1" pos="0.02 0.06 0.01" childclass="finger">
          <geom type="mesh" mesh="bone"/>
          <geom name="mcp1_wrap" type="cylinder" size="0.004 0.005" pos="0 0.03 0" quat="0.7071067811865476 0 0.7071067811865476 0" contype="0" conaffinity="0"/>
          <site name="mc1_via" pos="0 0.015 -0.007"/>
          <site name="mcp1_side" pos="0 0.03 -0.008"/>
          <body name="f1a" pos="0 0.032 0.001">
            <joint name="mcp1_flexion" pos="0.001 0.002 0" axis="1 0 0"/>
            <joint name="mcp1_abduction" pos="0.001 0.002 0" axis="0 0 1" range="-0.3 0.3"/>
            <geom type="mesh" mesh="bone"/>
            <site name="f1a_via" pos="0 0.012 -0.007"/>
            <site name="f1a_back" pos="0 0.015 0.007"/>
            <body name="f1b" pos="0 0.032 0" euler="0.1 0 0">
              <joint name="pip1_flexion" axis="1 0.1 0"/>
              <geom type="mesh" mesh="tip"/>
              <site name="f1b_insertion" pos="0 0.01 -0.005"/>
              <site name="f1b_back" pos="0 0.01 0.005"/>
            </body>
          </body>
        </body>
        <body name="mc2" pos="0.04 0.065 0.01" childclass="finger">
          <geom type="mesh" mesh="bone"/>
          <site name="mc2_back" pos="0 0.02 0.007"/>
          <body name="f2a" pos="0 0.032 0">
            <joint name="mcp2_flexion" axis="1 0 0"/>
            <geom type="mesh" mesh="tip"/>
            <site name="f2a_back" pos="0 0.012 0.006"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="flexor1">
      <site site="arm_origin2"/>
      <site site="palm_via"/>
      <site site="mc1_via"/>
      <geom geom="mcp1_wrap" sidesite="mcp1_side"/>
      <site site="f1a_via"/>
      <site site="f1b_insertion"/>
    </spatial>
    <spatial name="extensor1">
      <site site="arm_origin"/>
      <site site="f1a_back"/>
      <site site="f1b_back"/>
    </spatial>
    <spatial name="extensor2">
      <site site="mc2_back"/>
      <site site="f2a_back"/>
    </spatial>
    <spatial name="passive">
      <site site="palm_via"/>
      <site site="f2a_back"/>
    </spatial>
  </tendon>
  <actuator>
    <general name="EXT2" tendon="extensor2" forcelimited="true" forcerange="-5 20"/>
    <motor name="WRIST" joint="wrist_flexion" gear="1"/>
    <muscle name="FLEX1" tendon="flexor1" force="50"/>
    <muscle name="EXT1" tendon="extensor1" force="30"/>
  </actuator>
</mujoco>
