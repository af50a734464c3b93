<?xml version="1.0"?>
<robot name="floor">
  <link name="floor">
    <collision><origin xyz="0 0 -0.05"/><geometry><box size="4 4 0.1"/></geometry></collision>
  </link>
</robot>
