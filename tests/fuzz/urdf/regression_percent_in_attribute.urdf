<?xml version="1.0"?>
<!-- urdfdom put the material name into its error message and passed that
     to console_bridge as the printf format: %n wrote through a garbage pointer. -->
<robot name="cartpole">
  <material name="%s%n"/>
</robot>
