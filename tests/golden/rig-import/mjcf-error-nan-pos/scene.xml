<!-- A grasp scene for the contact tests (rig-import mjcf --object): a palm carried by two arm
     slides (the hand's base joints, as MyoDM's table-top scene carries MyoHand), a finger and a
     thumb of two hinges each facing each other (each below a welded base, as a
     metacarpal, where its chain starts), capsule skin that collides (contype 1), a box
     object on a table, free by MyoDM's six joints (slides along x y z, hinges about them), and a
     flexor and an extensor per digit. Its bones' mesh-free hulls come from the capsules; the
     table and the floor are the world's contact geoms. The muscles' length ranges are MuJoCo's
     own without the box (its compiler's search, which flexes each digit, does not converge
     against the box). -->
<mujoco model="pinch-scene">
  <compiler angle="radian"/>
  <default>
    <joint type="hinge" axis="0 1 0" damping="0.05" limited="true"/>
    <geom contype="0" conaffinity="0"/>
    <default class="skin">
      <geom type="capsule" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001"/>
    </default>
    <default class="object">
      <geom type="box" contype="1" conaffinity="1" condim="4" density="500" friction="1 0.5 0.01"/>
    </default>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1" pos="0 0 -0.5" contype="1" conaffinity="1"/>
    <geom name="table" type="box" size="0.2 0.2 0.02" pos="0 0 -0.02" contype="1" conaffinity="1"/>
    <body name="arm" pos="nan 0 0.09">
      <joint name="ARTx" type="slide" axis="1 0 0" range="-0.3 0.3"/>
      <joint name="ARTz" type="slide" axis="0 0 1" range="-0.3 0.3"/>
      <body name="palm">
        <geom type="box" size="0.04 0.02 0.01"/>
        <geom name="palm_skin" class="skin" fromto="-0.015 0 -0.012 0.015 0 -0.012" size="0.006"/>
        <site name="finger_origin" pos="0.02 0 0.012"/>
        <site name="finger_back_origin" pos="0.05 0 0.012"/>
        <site name="thumb_origin" pos="-0.02 0 0.012"/>
        <site name="thumb_back_origin" pos="-0.05 0 0.012"/>
        <body name="finger_base" pos="0.035 0 -0.005">
          <geom type="sphere" size="0.006"/>
        <body name="finger" pos="0 0 -0.005">
          <joint name="finger_mcp" axis="0 1 0" range="-0.3 1.2"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.04" size="0.007"/>
          <geom name="finger_skin" class="skin" fromto="0 0 -0.008 0 0 -0.04" size="0.008"/>
          <site name="finger_via" pos="-0.006 0 -0.02"/>
          <site name="finger_back" pos="0.006 0 -0.02"/>
          <body name="finger_tip" pos="0 0 -0.04">
            <joint name="finger_pip" axis="0 1 0" range="0 1.2"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.03" size="0.006"/>
            <geom name="finger_tip_skin" class="skin" fromto="0 0 -0.004 0 0 -0.03" size="0.007"/>
            <site name="finger_insertion" pos="-0.006 0 -0.015"/>
            <site name="finger_back_insertion" pos="0.006 0 -0.015"/>
            <site name="finger_end" pos="0 0 -0.034"/>
          </body>
        </body>
        </body>
        <body name="thumb_base" pos="-0.035 0 -0.005">
          <geom type="sphere" size="0.006"/>
        <body name="thumb" pos="0 0 -0.005">
          <joint name="thumb_mcp" axis="0 -1 0" range="-0.3 1.2"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.04" size="0.007"/>
          <geom name="thumb_skin" class="skin" fromto="0 0 -0.008 0 0 -0.04" size="0.008"/>
          <site name="thumb_via" pos="0.006 0 -0.02"/>
          <site name="thumb_back" pos="-0.006 0 -0.02"/>
          <body name="thumb_tip" pos="0 0 -0.04">
            <joint name="thumb_pip" axis="0 -1 0" range="0 1.2"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.03" size="0.006"/>
            <geom name="thumb_tip_skin" class="skin" fromto="0 0 -0.004 0 0 -0.03" size="0.007"/>
            <site name="thumb_insertion" pos="0.006 0 -0.015"/>
            <site name="thumb_back_insertion" pos="-0.006 0 -0.015"/>
            <site name="thumb_end" pos="0 0 -0.034"/>
          </body>
        </body>
        </body>
      </body>
    </body>
    <body name="box" pos="0 0 0.025">
      <joint name="OBJTx" type="slide" axis="1 0 0" limited="false" damping="0"/>
      <joint name="OBJTy" type="slide" axis="0 1 0" limited="false" damping="0"/>
      <joint name="OBJTz" type="slide" axis="0 0 1" limited="false" damping="0"/>
      <joint name="OBJRx" axis="1 0 0" limited="false" damping="0"/>
      <joint name="OBJRy" axis="0 1 0" limited="false" damping="0"/>
      <joint name="OBJRz" axis="0 0 1" limited="false" damping="0"/>
      <geom name="box_contact" class="object" size="0.025 0.025 0.025"/>
    </body>
  </worldbody>
  <tendon>
    <spatial name="finger_flexor">
      <site site="finger_origin"/>
      <site site="finger_via"/>
      <site site="finger_insertion"/>
    </spatial>
    <spatial name="thumb_flexor">
      <site site="thumb_origin"/>
      <site site="thumb_via"/>
      <site site="thumb_insertion"/>
    </spatial>
    <spatial name="finger_extensor">
      <site site="finger_back_origin"/>
      <site site="finger_back"/>
      <site site="finger_back_insertion"/>
    </spatial>
    <spatial name="thumb_extensor">
      <site site="thumb_back_origin"/>
      <site site="thumb_back"/>
      <site site="thumb_back_insertion"/>
    </spatial>
  </tendon>
  <actuator>
    <muscle name="finger_flexor" tendon="finger_flexor" force="40" lengthrange="0.0466 0.0805"/>
    <muscle name="thumb_flexor" tendon="thumb_flexor" force="40" lengthrange="0.0466 0.0805"/>
    <muscle name="finger_extensor" tendon="finger_extensor" force="20" lengthrange="0.0745 0.0845"/>
    <muscle name="thumb_extensor" tendon="thumb_extensor" force="20" lengthrange="0.0745 0.0845"/>
  </actuator>
</mujoco>
