<?xml version="1.0"?>
<robot name="floater">
  <link name="world"/>
  <link name="torso">
    <inertial><mass value="3"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="root_joint" type="floating">
    <parent link="world"/>
    <child link="torso"/>
  </joint>
</robot>
