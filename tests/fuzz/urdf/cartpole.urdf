<?xml version="1.0"?>
<!--
  The true cart-pole of cartpole-smc (read by src/model/urdf_truth.cpp).

  World frame (ROS REP 103, so rviz / pybullet show it the right way up):
    x  along the rail, positive to the right                  [m]
    y  into the screen for a camera at -y looking at +y
    z  up; gravity is (0, 0, -g)
  The origin is the pivot at x = 0, so with the project's convention
  (include/cartpole/model/cartpole_params.h) the pole tip is at
    (x - 2l sin(theta), 0, 2l cos(theta)).
  theta > 0 rotates the pole from upright towards -x: counter-clockwise on a
  screen with x right and z up, i.e. about -y. Hence the pole axis 0 -1 0.

  Links:
    rail  root link, fixed to the world (load with a fixed base); no mass.
    cart  box 0.3 x 0.2 x 0.1 m, 1.0 kg, on a prismatic joint along +x.
          Its frame is the pivot, on the box's top face; the cart only
          translates, so where its centre of mass sits does not change the
          dynamics (it is put at the box centre anyway).
    pole  thin uniform rod, 0.1 kg, full length 2l = 0.5 m, centre of mass
          l = 0.25 m above the pivot; inertia about the centre of mass
          m (2l)^2 / 12 = 0.1 * 0.25 / 12 kg m^2 about both transverse axes
          and 0 about its own axis (thin rod). The cylinder radius is for
          drawing only.
  Joint limits are effectively unbounded: the paper's reference makes the
  cart accelerate without bound.
-->
<robot name="cartpole">
  <material name="rail_grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <material name="cart_blue"><color rgba="0.2 0.4 0.8 1"/></material>
  <material name="pole_orange"><color rgba="0.9 0.5 0.1 1"/></material>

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
      <!-- solid box 0.3 x 0.2 x 0.1 m: m (b^2 + c^2) / 12 -->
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

  <joint name="cart_slider" type="prismatic">
    <parent link="rail"/>
    <child link="cart"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e12" velocity="1e12"/>
  </joint>

  <joint name="pole_hinge" type="continuous">
    <parent link="cart"/>
    <child link="pole"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
</robot>
