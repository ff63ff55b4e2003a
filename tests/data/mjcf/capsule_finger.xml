<!-- A finger of primitive geoms, after MyoSuite's myofinger_v0.xml (tendon-muscle-finger, by
     Vikash Kumar): no meshes, capsule bones, a nail ellipsoid, wrapping cylinders at the joints
     with side sites, and muscles whose peak force MuJoCo scales from scale / acc0 (force -1).
     rig-import mjcf makes its bones' hulls from the primitives and leaves the wrapping geoms out. -->
<mujoco model="capsule-finger">
  <compiler angle="degree"/>
  <default>
    <joint type="hinge" axis="0 1 0" damping="0.5" armature="0.01" limited="true" range="0 60"/>
    <default class="muscle">
      <muscle ctrllimited="true" ctrlrange="0 1" scale="10000"/>
    </default>
  </default>
  <worldbody>
    <site name="base_flex" pos="-0.02 0 0.28"/>
    <body name="palm" pos="0 0 0.3">
      <geom type="box" size="0.02 0.02 0.01" pos="-0.02 0 0"/>
      <site name="palm_flex" pos="-0.01 0 -0.015"/>
      <body name="proximal">
        <joint name="mcp"/>
        <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.018"/>
        <geom name="mcp_wrap" type="cylinder" fromto="0 0.005 0 0 -0.005 0" size="0.01"/>
        <site name="p_flex" pos="0.035 0 -0.02"/>
        <site name="mcp_side" pos="0 0 -0.03"/>
        <body name="middle" pos="0.1 0 0">
          <joint name="pip"/>
          <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.015"/>
          <geom name="pip_wrap" type="cylinder" fromto="0 0.005 0 0 -0.005 0" size="0.01"/>
          <site name="m_flex" pos="0.03 0 -0.016"/>
          <site name="pip_side" pos="0 0 -0.03"/>
          <body name="distal" pos="0.1 0 0">
            <joint name="dip"/>
            <geom type="capsule" fromto="0 0 0 0.07 0 0" size="0.012"/>
            <geom type="ellipsoid" pos="0.07 0 0.01" size="0.012 0.009 0.0025"/>
            <site name="d_flex" pos="0.03 0 -0.012"/>
            <site name="tip" pos="0.07 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="flexor">
      <site site="palm_flex"/>
      <geom geom="mcp_wrap" sidesite="mcp_side"/>
      <site site="p_flex"/>
      <geom geom="pip_wrap" sidesite="pip_side"/>
      <site site="m_flex"/>
      <site site="d_flex"/>
    </spatial>
  </tendon>
  <actuator>
    <muscle name="flexor" tendon="flexor" class="muscle"/>
  </actuator>
</mujoco>
