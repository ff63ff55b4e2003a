<mujoco>
  <worldbody>
    <body name="b"><bogus/></body>
  </worldbody>
</mujoco>
