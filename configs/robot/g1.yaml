# Unitree-G1-like humanoid (assets/g1/g1.xml, described in docs/robot.md). Joints in action order;
# PD gains are the training gains (unitree_rl_gym G1). Torque limits are the motors' ctrlrange in
# the MJCF. These gains alone do not hold the robot upright without a policy (see docs/robot.md).
robot:
  mjcf: assets/g1/g1.xml
  action_scale: 0.25
  spawn_height: 0.79
  base_body: pelvis
  torso_body: torso_link
  foot_bodies: [left_ankle_roll_link, right_ankle_roll_link]
  joints:
    - {name: left_hip_pitch, default_pos: -0.1, kp: 100, kd: 2}
    - {name: left_hip_roll, default_pos: 0.0, kp: 100, kd: 2}
    - {name: left_hip_yaw, default_pos: 0.0, kp: 100, kd: 2}
    - {name: left_knee, default_pos: 0.3, kp: 150, kd: 4}
    - {name: left_ankle_pitch, default_pos: -0.2, kp: 40, kd: 2}
    - {name: left_ankle_roll, default_pos: 0.0, kp: 40, kd: 2}
    - {name: right_hip_pitch, default_pos: -0.1, kp: 100, kd: 2}
    - {name: right_hip_roll, default_pos: 0.0, kp: 100, kd: 2}
    - {name: right_hip_yaw, default_pos: 0.0, kp: 100, kd: 2}
    - {name: right_knee, default_pos: 0.3, kp: 150, kd: 4}
    - {name: right_ankle_pitch, default_pos: -0.2, kp: 40, kd: 2}
    - {name: right_ankle_roll, default_pos: 0.0, kp: 40, kd: 2}
    - {name: waist_yaw, default_pos: 0.0, kp: 200, kd: 5}
    - {name: left_shoulder_pitch, default_pos: 0.3, kp: 40, kd: 1}
    - {name: left_shoulder_roll, default_pos: 0.25, kp: 40, kd: 1}
    - {name: left_shoulder_yaw, default_pos: 0.0, kp: 40, kd: 1}
    - {name: left_elbow, default_pos: 0.97, kp: 40, kd: 1}
    - {name: left_wrist_roll, default_pos: 0.15, kp: 40, kd: 1}
    - {name: right_shoulder_pitch, default_pos: 0.3, kp: 40, kd: 1}
    - {name: right_shoulder_roll, default_pos: -0.25, kp: 40, kd: 1}
    - {name: right_shoulder_yaw, default_pos: 0.0, kp: 40, kd: 1}
    - {name: right_elbow, default_pos: 0.97, kp: 40, kd: 1}
    - {name: right_wrist_roll, default_pos: -0.15, kp: 40, kd: 1}
