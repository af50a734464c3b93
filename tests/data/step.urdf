<?xml version="1.0"?>
<!-- A 5 cm step, 0.4 m deep, whose top face spans x in [0.20, 0.60], y in [-0.4, 0.4]. -->
<robot name="step">
  <link name="step">
    <collision>
      <origin xyz="0.4 0 0.025"/>
      <geometry><box size="0.4 0.8 0.05"/></geometry>
    </collision>
  </link>
</robot>
