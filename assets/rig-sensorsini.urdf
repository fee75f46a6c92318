<?xml version="1.0"?>
<!--
  The SensorsINI cart-pole (Sensors Group, Inst. of Neuroinformatics,
  UZH-ETH Zurich): a small belt-driven rig whose recordings are shipped in
  assets/recordings/ (MIT licence, assets/recordings/LICENSE). Every value
  is the lab's own published estimate, from its CartPoleSimulation
  repository (commit 29631817d1887ec46c4006a2ef144f35c2792d5d,
  CartPole_config_savefile.yml, copied in assets/recordings/README.md):
    M       = 0.23 kg        cart mass                      (cartpole.M)
    m       = 0.087 kg       pole mass                      (cartpole.m)
    L       = 0.395 / 2 m    pivot to the pole's centre     (cartpole.L)
    k       = 1/3            I = k m L^2 about the centre: a uniform rod
                             of full length 2L = 0.395 m    (cartpole.k)
    M_fric  = 6.34 N s/m     viscous cart friction          (cartpole.M_fric)
    J_fric  = 2.5e-4 N m s   viscous pivot friction         (cartpole.J_fric)
    cart_length = 0.044 m    (cartpole.cart_length)
  The lab's model is the rigid-body cart-pole of src/model/exact_model.h
  with these values (same equations, docs/recordings.md). Its actuator,
  u = u_max Q with u_max = 6.21 N, is in the scenario
  (assets/scenarios/rig-sensorsini.toml), the track's 0.44 m of travel
  (usable_track_length) too.

  Frames and axes as in assets/cartpole.urdf: x along the rail to the
  right, z up, the pivot at the cart frame's origin, the pole axis 0 -1 0
  so that theta > 0 is counter-clockwise (the lab's convention too).
  The cart's width and height and the rail are for drawing only (not
  published); a cart only translates, so its inertia does not matter.
-->
<robot name="rig_sensorsini">
  <material name="rail_grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <material name="cart_blue"><color rgba="0.2 0.4 0.8 1"/></material>
  <material name="pole_orange"><color rgba="0.9 0.5 0.1 1"/></material>

  <link name="rail">
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.5 0.02 0.01"/></geometry>
      <material name="rail_grey"/>
    </visual>
  </link>

  <link name="cart">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <!-- cartpole.M = 0.23 kg -->
      <mass value="0.23"/>
      <!-- solid box 0.044 x 0.05 x 0.03 m: m (b^2 + c^2) / 12 -->
      <inertia ixx="6.51666666666667e-05" ixy="0" ixz="0"
               iyy="5.43566666666667e-05" iyz="0"
               izz="8.50233333333333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <!-- cartpole.cart_length = 0.044 m along the rail -->
      <geometry><box size="0.044 0.05 0.03"/></geometry>
      <material name="cart_blue"/>
    </visual>
  </link>

  <link name="pole">
    <inertial>
      <!-- cartpole.L = 0.395 / 2 m: the centre of mass above the pivot -->
      <origin xyz="0 0 0.1975" rpy="0 0 0"/>
      <!-- cartpole.m = 0.087 kg -->
      <mass value="0.087"/>
      <!-- cartpole.k = 1/3: I = k m L^2 = m (2L)^2 / 12 = 0.087 * 0.395^2 / 12 -->
      <inertia ixx="0.00113118125" ixy="0" ixz="0"
               iyy="0.00113118125" iyz="0"
               izz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1975" rpy="0 0 0"/>
      <geometry><cylinder radius="0.004" length="0.395"/></geometry>
      <material name="pole_orange"/>
    </visual>
  </link>

  <joint name="cart_slider" type="prismatic">
    <parent link="rail"/>
    <child link="cart"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e12" velocity="1e12"/>
    <!-- cartpole.M_fric = 6.34 N s/m; no dry friction published -->
    <dynamics damping="6.34" friction="0"/>
  </joint>

  <joint name="pole_hinge" type="continuous">
    <parent link="cart"/>
    <child link="pole"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- cartpole.J_fric = 2.5e-4 N m s/rad; no dry friction published -->
    <dynamics damping="0.00025" friction="0"/>
  </joint>
</robot>
