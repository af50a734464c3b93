<?xml version="1.0"?>
<robot name="block">
  <link name="block">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><box size=">>>>>>>>>>>>>>%%%%%%%%%name='0.BBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBB%%%%%?%%%)%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%>>>>>>xyz>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>+>>>>>>>>>>>>>>>>>>>>>>>>0.2 0.2 0.2"/></geometry></collision>
  </link>
</robot>
