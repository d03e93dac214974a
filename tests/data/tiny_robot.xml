<!-- A tiny free-floating biped for scene and terrain tests: a pelvis box, a torso, two legs of
     hip and knee hinges with motors, feet named like the G1's, an IMU site. Collision bits as in
     assets/g1/g1.xml (robot contype=2 conaffinity=1, geom group 3), so it collides with the
     terrain and never with itself; no world geoms (the scene adds the terrain). -->
<mujoco model="tiny_robot">
  <compiler angle="radian"/>
  <default>
    <joint type="hinge" limited="true" range="-1.5 1.5" damping="0.5" armature="0.01"/>
    <geom contype="2" conaffinity="1" group="3" condim="3" density="500"/>
    <motor ctrllimited="true" ctrlrange="-20 20"/>
  </default>
  <worldbody>
    <body name="pelvis" pos="0 0 0.5">
      <freejoint name="root"/>
      <geom name="pelvis_collision" type="box" size="0.08 0.1 0.05"/>
      <body name="torso_link" pos="0 0 0.12">
        <geom name="torso_collision" type="box" size="0.06 0.08 0.07"/>
        <site name="imu" pos="0 0 0"/>
      </body>
      <body name="left_thigh" pos="0 0.06 -0.05">
        <joint name="left_hip" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.18" size="0.025"/>
        <body name="left_ankle_roll_link" pos="0 0 -0.2">
          <joint name="left_knee" axis="0 1 0" range="0 2"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.18" size="0.02"/>
          <geom name="left_foot" type="sphere" pos="0 0 -0.2" size="0.03"/>
        </body>
      </body>
      <body name="right_thigh" pos="0 -0.06 -0.05">
        <joint name="right_hip" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.18" size="0.025"/>
        <body name="right_ankle_roll_link" pos="0 0 -0.2">
          <joint name="right_knee" axis="0 1 0" range="0 2"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.18" size="0.02"/>
          <geom name="right_foot" type="sphere" pos="0 0 -0.2" size="0.03"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="left_hip" joint="left_hip"/>
    <motor name="left_knee" joint="left_knee"/>
    <motor name="right_hip" joint="right_hip"/>
    <motor name="right_knee" joint="right_knee"/>
  </actuator>
</mujoco>
