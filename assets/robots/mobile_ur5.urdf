<?xml version="1.0"?>
<!--
  movegrasp's 9-DOF mobile manipulator: a differential-drive base, a UR5 and a Robotiq 2F-85.

  Base: planar joints base_x, base_y (prismatic, world x and y) and base_yaw (continuous, world z)
  place base_link on the floor. The non-holonomic constraint of the differential drive
  (xdot sin yaw - ydot cos yaw = 0) is the planner's business, not the model's.
  Footprint: a 0.80 m (x) by 0.60 m (y) box, 0.45 m tall, base_link at the centre of its bottom face.

  Arm: a UR5 written directly from its standard Denavit-Hartenberg table
      d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823,
      alpha = (pi/2, 0, 0, pi/2, -pi/2, 0).
  Joint i turns about z of its own origin; the origin of joint i+1 is the DH transform
  Tz(d_i) Tx(a_i) Rx(alpha_i) of joint i, and tool0 (the flange) is Tz(d6) after wrist_3.
  With every joint at zero the flange sits at (-0.81725, -0.19145, -0.005491) in arm_base_link.
  Limits +-2 pi on every arm joint, rate limit pi rad/s.
  Mount: arm_base_link at (0.25, 0, 0.45) in base_link: on the top plate, 0.25 m ahead of the centre.

  Gripper: a Robotiq 2F-85 on the flange as a fixed tool frame. gripper_tcp is the centre between the
  finger pads, 0.150 m from the flange along its z axis (coupling plus body plus finger to the pad
  centre). Frame convention: z is the approach direction (palm to fingertips), y the direction in
  which the fingers close, x = y cross z.
-->
<robot name="mobile_ur5">
  <link name="world"/>
  <link name="base_x_link"/>
  <link name="base_y_link"/>
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <geometry><box size="0.80 0.60 0.45"/></geometry>
    </collision>
  </link>
  <link name="arm_base_link"/>
  <link name="shoulder_link"/>
  <link name="upper_arm_link"/>
  <link name="forearm_link"/>
  <link name="wrist_1_link"/>
  <link name="wrist_2_link"/>
  <link name="wrist_3_link"/>
  <link name="tool0"/>
  <link name="gripper_tcp"/>

  <joint name="base_x" type="prismatic">
    <parent link="world"/><child link="base_x_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1000" upper="1000" effort="1000" velocity="2.0"/>
  </joint>
  <joint name="base_y" type="prismatic">
    <parent link="base_x_link"/><child link="base_y_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1000" upper="1000" effort="1000" velocity="2.0"/>
  </joint>
  <joint name="base_yaw" type="continuous">
    <parent link="base_y_link"/><child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit effort="1000" velocity="3.141592653589793"/>
  </joint>
  <joint name="arm_mount" type="fixed">
    <parent link="base_link"/><child link="arm_base_link"/>
    <origin xyz="0.25 0 0.45" rpy="0 0 0"/>
  </joint>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="arm_base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0.089159" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="wrist_3_link"/><child link="tool0"/>
    <origin xyz="0 0 0.0823" rpy="0 0 0"/>
  </joint>
  <joint name="gripper_mount" type="fixed">
    <parent link="tool0"/><child link="gripper_tcp"/>
    <origin xyz="0 0 0.150" rpy="0 0 0"/>
  </joint>
</robot>
