<?xml version="1.0"?>
<!-- Three unit cubes from mesh files, one per format, for the mesh loader's known answers.
     The folder is called like the package the URDF names, as in a ROS package tree. -->
<robot name="cube_robot">
  <link name="base">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <collision>
      <geometry>
        <mesh filename="package://mcsp_test_meshes/unit_cube.stl"/>
      </geometry>
    </collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="scaled"/>
    <origin xyz="0 0 2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="scaled">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <geometry>
        <mesh filename="unit_cube.obj" scale="0.5 1 2"/>
      </geometry>
    </collision>
  </link>
  <joint name="j2" type="revolute">
    <parent link="scaled"/>
    <child link="millimetres"/>
    <origin xyz="0 0 3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="millimetres">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <collision>
      <geometry>
        <mesh filename="package://mcsp_test_meshes/unit_cube_mm.dae"/>
      </geometry>
    </collision>
  </link>
</robot>
