<mujoco model="tip_sites">
  <!-- A small hand for the end effectors' sites (tests/unit/mjcf_rig_test.cpp, the
       rig-import golden cases mjcf-end-site*): a palm and two fingers of two bones, a flexor
       each. The tip b1 carries its flexor's insertion and one site that no tendon uses
       (tip1), and a nail welded to it with a site of its own; the tip b2 carries two sites
       that no tendon uses (pad2, nail2), so that neither is the fingertip by itself. -->
  <compiler angle="radian"/>
  <asset>
    <mesh name="palm" vertex="0 0 -0.01  0.05 0 -0.01  0 0.05 -0.01  0.05 0.05 -0.01  0 0 0.01  0.05 0 0.01  0 0.05 0.01  0.05 0.05 0.01"/>
    <mesh name="bone" vertex="-0.005 0 -0.005  0.005 0 -0.005  -0.005 0.03 -0.005  0.005 0.03 -0.005  -0.005 0 0.005  0.005 0 0.005  -0.005 0.03 0.005  0.005 0.03 0.005"/>
    <mesh name="tip" vertex="-0.004 0 -0.004  0.004 0 -0.004  -0.003 0.02 -0.003  0.003 0.02 -0.003  -0.004 0 0.004  0.004 0 0.004  -0.003 0.02 0.003  0.003 0.024 0.003"/>
    <mesh name="nail" vertex="-0.003 0 0  0.003 0 0  -0.003 0.008 0  0.003 0.008 0  -0.003 0 0.001  0.003 0 0.001  -0.003 0.008 0.001  0.003 0.008 0.001"/>
  </asset>
  <default>
    <joint limited="true" range="0 1.5" axis="1 0 0"/>
  </default>
  <worldbody>
    <body name="palm" pos="0 0 1">
      <geom type="mesh" mesh="palm"/>
      <site name="palm1" pos="0.01 0.02 -0.012"/>
      <site name="palm2" pos="0.04 0.02 -0.012"/>
      <body name="a1" pos="0.01 0.05 0">
        <joint name="mcp1_flexion"/>
        <geom type="mesh" mesh="bone"/>
        <site name="a1_via" pos="0 0.015 -0.006"/>
        <body name="b1" pos="0 0.03 0">
          <joint name="pip1_flexion"/>
          <geom type="mesh" mesh="tip"/>
          <site name="b1_insertion" pos="0 0.008 -0.005"/>
          <site name="tip1" pos="0 0.021 -0.002"/>
          <body name="nail1" pos="0 0.012 0.003">
            <geom type="mesh" mesh="nail"/>
            <site name="nail1_top" pos="0 0.006 0.001"/>
          </body>
        </body>
      </body>
      <body name="a2" pos="0.04 0.05 0">
        <joint name="mcp2_flexion"/>
        <geom type="mesh" mesh="bone"/>
        <site name="a2_via" pos="0 0.015 -0.006"/>
        <body name="b2" pos="0 0.03 0">
          <joint name="pip2_flexion"/>
          <geom type="mesh" mesh="tip"/>
          <site name="b2_insertion" pos="0 0.008 -0.005"/>
          <site name="pad2" pos="0 0.018 -0.004"/>
          <site name="nail2" pos="0 0.018 0.004"/>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="flexor1">
      <site site="palm1"/>
      <site site="a1_via"/>
      <site site="b1_insertion"/>
    </spatial>
    <spatial name="flexor2">
      <site site="palm2"/>
      <site site="a2_via"/>
      <site site="b2_insertion"/>
    </spatial>
  </tendon>
  <actuator>
    <muscle name="FLEX1" tendon="flexor1" force="20"/>
    <muscle name="FLEX2" tendon="flexor2" force="20"/>
  </actuator>
</mujoco>
