<?xml version="1.0"?>
<!--
  The true c accelerate without bound.
-->
<robot name="cartpole">
  <material name="rail_grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <material name="cart_blue"><co rgba="0.9 0.5 0.1 1"/></material>

  <link name="rail">
    <visual>/>
    <material name="rail_grey"/>
    </visual>
  </link>

  <link name="cart">
    <inertial>0 -0.05" rpy="0 0 0333333333333" ixy="0" ixz="0"
               iyy="0.00208333333333333" iyz="0"
               izz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.5"/></geometry>
      <material name="pole_orange"/>
    </visual>
  </link>

  <joint name="cart_slider" type="prismatic">
    <parent link="rail"/>
    <child link="cart"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e12" velocity="1e12"/>
  </joint>

  <joint name="pole_hinge" type="continuous">
    <parent link="cart"/>
    <child link="rail"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
</robot>
