<?xml version="1.0"?>
<!--
  The cart-pole of assets/cartpole.urdf with a 20 g point mass (a sensor, a
  weight) at the pole's tip on a fixed joint, and the rig's joint friction
  in <dynamics>: the truth a scenario gets with truth.urdf = this file
  (docs/truth.md, "The URDF"). The loader merges the fixed link into the
  pole as the tip mass (truth.tip_mass = 0.02 kg) and reads
    cart_slider  damping 0.5 N s/m (belt and bearings), friction 1.0 N
    pole_hinge   damping 0.0005 N m s/rad, friction 0.002 N m
  as truth.cart_viscous / cart_coulomb and pivot_viscous / pivot_coulomb.
  Any truth.* key that a scenario sets overrides the file.
  The tip has no inertia of its own (a point mass): the truth models a
  point mass at the tip, and the loader refuses a tip with inertia.
-->
<robot name="cartpole_tipmass">
  <material name="rail_grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <material name="cart_blue"><color rgba="0.2 0.4 0.8 1"/></material>
  <material name="pole_orange"><color rgba="0.9 0.5 0.1 1"/></material>
  <material name="tip_red"><color rgba="0.8 0.1 0.1 1"/></material>

  <link name="rail">
    <visual>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><box size="20 0.02 0.02"/></geometry>
      <material name="rail_grey"/>
    </visual>
  </link>

  <link name="cart">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.00416666666666667" ixy="0" ixz="0"
               iyy="0.00833333333333333" iyz="0"
               izz="0.0108333333333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.3 0.2 0.1"/></geometry>
      <material name="cart_blue"/>
    </visual>
  </link>

  <link name="pole">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="0.1"/>
      <!-- thin uniform rod: m (2l)^2 / 12 = 0.1 * 0.5^2 / 12 -->
      <inertia ixx="0.00208333333333333" ixy="0" ixz="0"
               iyy="0.00208333333333333" iyz="0"
               izz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.5"/></geometry>
      <material name="pole_orange"/>
    </visual>
  </link>

  <link name="tip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.015"/></geometry>
      <material name="tip_red"/>
    </visual>
  </link>

  <joint name="cart_slider" type="prismatic">
    <parent link="rail"/>
    <child link="cart"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e12" velocity="1e12"/>
    <dynamics damping="0.5" friction="1.0"/>
  </joint>

  <joint name="pole_hinge" type="continuous">
    <parent link="cart"/>
    <child link="pole"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <dynamics damping="0.0005" friction="0.002"/>
  </joint>

  <joint name="tip_mount" type="fixed">
    <parent link="pole"/>
    <child link="tip"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
</robot>
