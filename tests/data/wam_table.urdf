<?xml version="1.0"?>
<!-- A table beside an arm: top face at z = 0.30 spanning x in [0.55, 1.15], y in [-0.30, 0.60]. -->
<robot name="wam_table">
  <link name="table">
    <collision name="top">
      <origin xyz="0.85 0.15 0.15"/>
      <geometry><box size="0.6 0.9 0.3"/></geometry>
    </collision>
  </link>
</robot>
