<?xml version="1.0"?>
<!-- The block of block.urdf without its collision box. -->
<robot name="block">
  <link name="block">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
</robot>
