<?xml version="1.0"?>
<!-- A 15 cm platform, 0.8 m deep, whose top face spans x in [0.60, 1.40], y in [-0.5, 0.5]. -->
<robot name="platform">
  <link name="platform">
    <collision>
      <origin xyz="1.0 0 0.075"/>
      <geometry><box size="0.8 1.0 0.15"/></geometry>
    </collision>
  </link>
</robot>
