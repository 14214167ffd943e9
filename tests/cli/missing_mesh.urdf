<?xml version="1.0"?>
<robot name="missing_mesh">
  <link name="base">
    <visual><geometry><mesh filename="meshes/base.stl"/></geometry></visual>
  </link>
</robot>
