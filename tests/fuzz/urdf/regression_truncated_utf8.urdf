<?xml version="1.0"?>
<!-- A URDF cut short after the lead byte of a two-byte UTF-8 character:
     TinyXML stepped over the missing byte, past the end of the text. -->
<robot name="cartpole">
  <link name="pole">
    <inertial>
      <inertia ixx="0.00208333333333Ã