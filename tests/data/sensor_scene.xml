<!-- Sensor test scene: a 10 m x 10 m heightfield (0.05 m cells) terrain (geom "terrain", group 0; the test
     fills hfield_data) and a small robot-like body in front of a head with the two sensors:
     a camera "depth_camera" (+ a site of the same pose) looking forward and 40 deg down, and an
     upside-down "lidar" site inside the head sphere (the housing the rays must not hit).
     Geoms: group 1 visual (hit by the sensors), one invisible group-1 geom (alpha 0, never hit,
     as with mj_ray), one group-3 collision geom (not in the sensors' groups). -->
<mujoco model="sensor_scene">
  <compiler angle="radian"/>
  <asset>
    <hfield name="terrain" nrow="201" ncol="201" size="5.0 5.0 0.5 0.1"/>
  </asset>
  <worldbody>
    <geom name="terrain" type="hfield" hfield="terrain" pos="0 0 -0.2" group="0"/>
    <body name="robot" pos="0 0 0.6">
      <freejoint name="root"/>
      <geom name="torso" type="box" size="0.08 0.12 0.15" pos="0 0 0.1" group="1"/>
      <geom name="arm" type="capsule" fromto="0.1 0.2 0.2 0.45 0.2 -0.1" size="0.03" group="1"/>
      <geom name="hand" type="sphere" pos="0.5 0 -0.25" size="0.06" group="1"/>
      <geom name="ghost" type="box" pos="0.6 0 -0.35" size="0.05 0.05 0.05" group="1"
            rgba="1 1 1 0"/>
      <geom name="collision_only" type="sphere" pos="0.7 0 -0.3" size="0.05" group="3"/>
      <body name="head" pos="0 0 0.35">
        <geom name="head" type="sphere" size="0.07" group="1"/>
        <camera name="depth_camera" pos="0.08 0 0" xyaxes="0 -1 0 0.642788 0 0.766044"/>
        <site name="depth_camera" pos="0.08 0 0" xyaxes="0 -1 0 0.642788 0 0.766044"/>
        <site name="lidar" pos="0 0 0.02" quat="0 1 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
