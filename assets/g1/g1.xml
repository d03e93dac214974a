<!-- Unitree-G1-like humanoid, 23 actuated hinge joints, built from primitive geoms with the
     published G1 joint ranges, torque limits and link masses (see docs/robot.md).

     Standalone model (loads alone with mj_loadXML) and include-able by the scene builder, which
     adds the terrain and sets timestep/solver: this file deliberately has no floor, <option> or
     <size>.

     Collision filter. MuJoCo collides geoms a and b iff
       (contype_a & conaffinity_b) || (contype_b & conaffinity_a).
     Terrain geoms (added by the scene): contype=1 conaffinity=1.
     Robot collision geoms: contype=2 conaffinity=1, hence
       robot-robot:   (2 & 1) || (2 & 1) = 0  -> never (no self-collision),
       robot-terrain: (2 & 1) || (1 & 1) = 1  -> always.
     Visual geoms: contype=0 conaffinity=0 (never collide).
     Geom groups: 0 terrain (scene), 1 robot visual, 3 robot collision. Sensor rays select group 0.

     Collision geoms: 4 spheres per foot (cheap on heightfields: one contact per sphere instead of
     one per touched cell for a box), pelvis, torso and head (illegal-contact bodies), shanks
     (knee_link) and hands. Mass comes from the explicit <inertial> of each body only. -->
<mujoco model="g1">
  <compiler angle="radian"/>

  <default>
    <joint type="hinge" limited="true" armature="0.01" damping="0.1"/>
    <motor gear="1" ctrllimited="true"/>
    <geom condim="3" friction="1 0.005 0.0001"/>
    <site group="4" rgba="1 0.3 0.3 1"/>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.75 1"/>
    </default>
    <default class="collision">
      <geom contype="2" conaffinity="1" group="3" rgba="0.9 0.5 0.2 0.5"/>
      <default class="foot">
        <geom friction="1 0.005 0.0001"/>
      </default>
    </default>
  </default>
  <worldbody>
    <body name="pelvis" pos="0 0 0.79">
      <freejoint name="root"/>
      <inertial pos="0 0 -0.07" mass="3.81" diaginertia="0.02159 0.012446 0.02159"/>
      <geom class="visual" type="box" pos="0 0 -0.05" size="0.06 0.1 0.06"/>
      <geom name="pelvis_collision" class="collision" type="capsule" fromto="0 -0.08 -0.06 0 0.08 -0.06" size="0.06"/>
      <body name="left_hip_pitch_link" pos="0 0.0645 -0.1027">
        <joint name="left_hip_pitch" axis="0 1 0" range="-2.53 2.88"/>
        <inertial pos="0 0.03 -0.015" mass="1.35" diaginertia="0.00144 0.00144 0.00144"/>
        <geom class="visual" type="capsule" fromto="0 -0.01 0 0 0.05 0" size="0.045"/>
        <body name="left_hip_roll_link" pos="0 0.052 -0.0305">
          <joint name="left_hip_roll" axis="1 0 0" range="-0.52 2.97"/>
          <inertial pos="0 0 -0.07" mass="1.52" diaginertia="0.00263467 0.00285 0.00183667"/>
          <geom class="visual" type="capsule" fromto="-0.04 0 0 0.04 0 0" size="0.045"/>
          <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.1" size="0.045"/>
          <body name="left_hip_yaw_link" pos="0 0 -0.124">
            <joint name="left_hip_yaw" axis="0 0 1" range="-2.76 2.76"/>
            <inertial pos="0 0 -0.08" mass="1.7" diaginertia="0.0057375 0.0057375 0.002295"/>
            <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.177" size="0.05"/>
            <body name="left_knee_link" pos="0 0 -0.177">
              <joint name="left_knee" axis="0 1 0" range="-0.087 2.88"/>
              <inertial pos="0 0 -0.12" mass="1.93" diaginertia="0.0155043 0.0155043 0.00205867"/>
              <geom class="visual" type="sphere" pos="0 0 0" size="0.05"/>
              <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.3" size="0.04"/>
              <geom name="left_shank" class="collision" type="capsule" fromto="0 0 -0.02 0 0 -0.22" size="0.045"/>
              <body name="left_ankle_pitch_link" pos="0 0 -0.3">
                <joint name="left_ankle_pitch" axis="0 1 0" range="-0.87 0.52"/>
                <inertial pos="0 0 0" mass="0.07" diaginertia="1.05e-05 1.05e-05 1.05e-05"/>
                <geom class="visual" type="sphere" pos="0 0 0" size="0.025"/>
                <body name="left_ankle_roll_link" pos="0 0 -0.0176">
                  <joint name="left_ankle_roll" axis="1 0 0" range="-0.26 0.26"/>
                  <inertial pos="0.035 0 -0.025" mass="0.61" diaginertia="0.000294833 0.00151483 0.00171817"/>
                  <geom class="visual" type="box" pos="0.035 0 -0.025" size="0.085 0.035 0.015"/>
                  <geom name="left_foot_heel_l" class="foot" type="sphere" pos="-0.035 0.025 -0.025" size="0.015"/>
                  <geom name="left_foot_heel_r" class="foot" type="sphere" pos="-0.035 -0.025 -0.025" size="0.015"/>
                  <geom name="left_foot_toe_l" class="foot" type="sphere" pos="0.105 0.025 -0.025" size="0.015"/>
                  <geom name="left_foot_toe_r" class="foot" type="sphere" pos="0.105 -0.025 -0.025" size="0.015"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="right_hip_pitch_link" pos="0 -0.0645 -0.1027">
        <joint name="right_hip_pitch" axis="0 1 0" range="-2.53 2.88"/>
        <inertial pos="0 -0.03 -0.015" mass="1.35" diaginertia="0.00144 0.00144 0.00144"/>
        <geom class="visual" type="capsule" fromto="0 0.01 0 0 -0.05 0" size="0.045"/>
        <body name="right_hip_roll_link" pos="0 -0.052 -0.0305">
          <joint name="right_hip_roll" axis="1 0 0" range="-2.97 0.52"/>
          <inertial pos="0 0 -0.07" mass="1.52" diaginertia="0.00263467 0.00285 0.00183667"/>
          <geom class="visual" type="capsule" fromto="-0.04 0 0 0.04 0 0" size="0.045"/>
          <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.1" size="0.045"/>
          <body name="right_hip_yaw_link" pos="0 0 -0.124">
            <joint name="right_hip_yaw" axis="0 0 1" range="-2.76 2.76"/>
            <inertial pos="0 0 -0.08" mass="1.7" diaginertia="0.0057375 0.0057375 0.002295"/>
            <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.177" size="0.05"/>
            <body name="right_knee_link" pos="0 0 -0.177">
              <joint name="right_knee" axis="0 1 0" range="-0.087 2.88"/>
              <inertial pos="0 0 -0.12" mass="1.93" diaginertia="0.0155043 0.0155043 0.00205867"/>
              <geom class="visual" type="sphere" pos="0 0 0" size="0.05"/>
              <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.3" size="0.04"/>
              <geom name="right_shank" class="collision" type="capsule" fromto="0 0 -0.02 0 0 -0.22" size="0.045"/>
              <body name="right_ankle_pitch_link" pos="0 0 -0.3">
                <joint name="right_ankle_pitch" axis="0 1 0" range="-0.87 0.52"/>
                <inertial pos="0 0 0" mass="0.07" diaginertia="1.05e-05 1.05e-05 1.05e-05"/>
                <geom class="visual" type="sphere" pos="0 0 0" size="0.025"/>
                <body name="right_ankle_roll_link" pos="0 0 -0.0176">
                  <joint name="right_ankle_roll" axis="1 0 0" range="-0.26 0.26"/>
                  <inertial pos="0.035 0 -0.025" mass="0.61" diaginertia="0.000294833 0.00151483 0.00171817"/>
                  <geom class="visual" type="box" pos="0.035 0 -0.025" size="0.085 0.035 0.015"/>
                  <geom name="right_foot_heel_l" class="foot" type="sphere" pos="-0.035 0.025 -0.025" size="0.015"/>
                  <geom name="right_foot_heel_r" class="foot" type="sphere" pos="-0.035 -0.025 -0.025" size="0.015"/>
                  <geom name="right_foot_toe_l" class="foot" type="sphere" pos="0.105 0.025 -0.025" size="0.015"/>
                  <geom name="right_foot_toe_r" class="foot" type="sphere" pos="0.105 -0.025 -0.025" size="0.015"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="torso_link" pos="0 0 0">
        <joint name="waist_yaw" axis="0 0 1" range="-2.62 2.62"/>
        <inertial pos="0 0 0.19" mass="9.84" diaginertia="0.129232 0.094792 0.076424"/>
        <geom class="visual" type="capsule" fromto="0 0 0 0 0 0.08" size="0.06"/>
        <geom class="visual" type="box" pos="0 0 0.2" size="0.07 0.11 0.13"/>
        <geom class="visual" type="capsule" fromto="0 0 0.33 0 0 0.38" size="0.03"/>
        <geom name="head" class="visual" type="sphere" pos="0 0 0.44" size="0.065"/>
        <geom name="torso_collision" class="collision" type="capsule" fromto="0 0 0.1 0 0 0.3" size="0.1"/>
        <geom name="head_collision" class="collision" type="sphere" pos="0 0 0.44" size="0.065"/>
        <site name="imu" pos="-0.04 0 0.15" size="0.01"/>
        <!-- D435-like depth camera on the head front, pitched 0.8308 rad (47.6 deg) down.
             MuJoCo camera frame: looks along -z, +y is image up, +x image right. -->
        <camera name="depth_camera" pos="0.075 0.0175 0.42" xyaxes="0 -1 0 0.738 0 0.675" fovy="62"/>
        <site name="depth_camera" pos="0.075 0.0175 0.42" xyaxes="0 -1 0 0.738 0 0.675" size="0.01"/>
        <!-- MID-360-like LiDAR in the head, mounted upside down: 180 deg about x, so its z axis
             points down and its -7..52 deg elevation band looks 7 deg up .. 52 deg down. -->
        <site name="lidar" pos="0 0 0.416" quat="0 1 0 0" size="0.01"/>
        <body name="left_shoulder_pitch_link" pos="0 0.1 0.238">
          <joint name="left_shoulder_pitch" axis="0 1 0" range="-3.09 2.67"/>
          <inertial pos="0 0.035 -0.01" mass="0.72" diaginertia="0.000588 0.000588 0.000588"/>
          <geom class="visual" type="capsule" fromto="0 0 0 0 0.04 0" size="0.04"/>
          <body name="left_shoulder_roll_link" pos="0 0.038 -0.014">
            <joint name="left_shoulder_roll" axis="1 0 0" range="-1.59 2.25"/>
            <inertial pos="0 0 -0.06" mass="0.64" diaginertia="0.000725333 0.000725333 0.000384"/>
            <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.09" size="0.035"/>
            <body name="left_shoulder_yaw_link" pos="0 0.006 -0.1032">
              <joint name="left_shoulder_yaw" axis="0 0 1" range="-2.62 2.62"/>
              <inertial pos="0 0 -0.05" mass="0.6" diaginertia="0.00065125 0.00065125 0.0003025"/>
              <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.08" size="0.032"/>
              <body name="left_elbow_link" pos="0.0158 0 -0.0805">
                <joint name="left_elbow" axis="0 1 0" range="-1.05 2.09"/>
                <inertial pos="0.05 0 -0.005" mass="0.6" diaginertia="0.00025 0.000625 0.000625"/>
                <geom class="visual" type="sphere" pos="0 0 0" size="0.035"/>
                <geom class="visual" type="capsule" fromto="0 0 0 0.1 0 -0.01" size="0.03"/>
                <body name="left_wrist_roll_link" pos="0.1 0.0019 -0.01">
                  <joint name="left_wrist_roll" axis="1 0 0" range="-1.97 1.97"/>
                  <inertial pos="0.06 0 0" mass="0.49" diaginertia="0.000204167 0.000690083 0.000690083"/>
                  <geom class="visual" type="capsule" fromto="0 0 0 0.06 0 0" size="0.027"/>
                  <geom class="visual" type="sphere" pos="0.1 0 0" size="0.035"/>
                  <geom name="left_hand" class="collision" type="sphere" pos="0.1 0 0" size="0.035"/>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="right_shoulder_pitch_link" pos="0 -0.1 0.238">
          <joint name="right_shoulder_pitch" axis="0 1 0" range="-3.09 2.67"/>
          <inertial pos="0 -0.035 -0.01" mass="0.72" diaginertia="0.000588 0.000588 0.000588"/>
          <geom class="visual" type="capsule" fromto="0 0 0 0 -0.04 0" size="0.04"/>
          <body name="right_shoulder_roll_link" pos="0 -0.038 -0.014">
            <joint name="right_shoulder_roll" axis="1 0 0" range="-2.25 1.59"/>
            <inertial pos="0 0 -0.06" mass="0.64" diaginertia="0.000725333 0.000725333 0.000384"/>
            <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.09" size="0.035"/>
            <body name="right_shoulder_yaw_link" pos="0 -0.006 -0.1032">
              <joint name="right_shoulder_yaw" axis="0 0 1" range="-2.62 2.62"/>
              <inertial pos="0 0 -0.05" mass="0.6" diaginertia="0.00065125 0.00065125 0.0003025"/>
              <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.08" size="0.032"/>
              <body name="right_elbow_link" pos="0.0158 0 -0.0805">
                <joint name="right_elbow" axis="0 1 0" range="-1.05 2.09"/>
                <inertial pos="0.05 0 -0.005" mass="0.6" diaginertia="0.00025 0.000625 0.000625"/>
                <geom class="visual" type="sphere" pos="0 0 0" size="0.035"/>
                <geom class="visual" type="capsule" fromto="0 0 0 0.1 0 -0.01" size="0.03"/>
                <body name="right_wrist_roll_link" pos="0.1 -0.0019 -0.01">
                  <joint name="right_wrist_roll" axis="1 0 0" range="-1.97 1.97"/>
                  <inertial pos="0.06 0 0" mass="0.49" diaginertia="0.000204167 0.000690083 0.000690083"/>
                  <geom class="visual" type="capsule" fromto="0 0 0 0.06 0 0" size="0.027"/>
                  <geom class="visual" type="sphere" pos="0.1 0 0" size="0.035"/>
                  <geom name="right_hand" class="collision" type="sphere" pos="0.1 0 0" size="0.035"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- One torque motor per joint, same name as the joint, in action order; ctrlrange is the
       torque limit the PD controller clips to. -->
  <actuator>
    <motor name="left_hip_pitch" joint="left_hip_pitch" gear="1" ctrllimited="true" ctrlrange="-88 88"/>
    <motor name="left_hip_roll" joint="left_hip_roll" gear="1" ctrllimited="true" ctrlrange="-88 88"/>
    <motor name="left_hip_yaw" joint="left_hip_yaw" gear="1" ctrllimited="true" ctrlrange="-88 88"/>
    <motor name="left_knee" joint="left_knee" gear="1" ctrllimited="true" ctrlrange="-139 139"/>
    <motor name="left_ankle_pitch" joint="left_ankle_pitch" gear="1" ctrllimited="true" ctrlrange="-50 50"/>
    <motor name="left_ankle_roll" joint="left_ankle_roll" gear="1" ctrllimited="true" ctrlrange="-50 50"/>
    <motor name="right_hip_pitch" joint="right_hip_pitch" gear="1" ctrllimited="true" ctrlrange="-88 88"/>
    <motor name="right_hip_roll" joint="right_hip_roll" gear="1" ctrllimited="true" ctrlrange="-88 88"/>
    <motor name="right_hip_yaw" joint="right_hip_yaw" gear="1" ctrllimited="true" ctrlrange="-88 88"/>
    <motor name="right_knee" joint="right_knee" gear="1" ctrllimited="true" ctrlrange="-139 139"/>
    <motor name="right_ankle_pitch" joint="right_ankle_pitch" gear="1" ctrllimited="true" ctrlrange="-50 50"/>
    <motor name="right_ankle_roll" joint="right_ankle_roll" gear="1" ctrllimited="true" ctrlrange="-50 50"/>
    <motor name="waist_yaw" joint="waist_yaw" gear="1" ctrllimited="true" ctrlrange="-88 88"/>
    <motor name="left_shoulder_pitch" joint="left_shoulder_pitch" gear="1" ctrllimited="true" ctrlrange="-25 25"/>
    <motor name="left_shoulder_roll" joint="left_shoulder_roll" gear="1" ctrllimited="true" ctrlrange="-25 25"/>
    <motor name="left_shoulder_yaw" joint="left_shoulder_yaw" gear="1" ctrllimited="true" ctrlrange="-25 25"/>
    <motor name="left_elbow" joint="left_elbow" gear="1" ctrllimited="true" ctrlrange="-25 25"/>
    <motor name="left_wrist_roll" joint="left_wrist_roll" gear="1" ctrllimited="true" ctrlrange="-25 25"/>
    <motor name="right_shoulder_pitch" joint="right_shoulder_pitch" gear="1" ctrllimited="true" ctrlrange="-25 25"/>
    <motor name="right_shoulder_roll" joint="right_shoulder_roll" gear="1" ctrllimited="true" ctrlrange="-25 25"/>
    <motor name="right_shoulder_yaw" joint="right_shoulder_yaw" gear="1" ctrllimited="true" ctrlrange="-25 25"/>
    <motor name="right_elbow" joint="right_elbow" gear="1" ctrllimited="true" ctrlrange="-25 25"/>
    <motor name="right_wrist_roll" joint="right_wrist_roll" gear="1" ctrllimited="true" ctrlrange="-25 25"/>
  </actuator>

  <keyframe>
    <key name="home" qpos="0 0 0.79 1 0 0 0 -0.1 0 0 0.3 -0.2 0 -0.1 0 0 0.3 -0.2 0 0 0.3 0.25 0 0.97 0.15 0.3 -0.25 0 0.97 -0.15"/>
  </keyframe>
</mujoco>
