<?xml version="1.0" encoding="UTF-8"?>
<world xmlns="http://graspwright.org/xml/1" version="1" name="Trident hand over a pen">
  <hand name="trident" href="../hands/trident/trident.gwhand.xml">
    <pose xyz="0 0 0.215" rpy="3.141592653589793 0 0"/>
    <joint name="finger_1_distal_joint" value="1.1944"/>
    <joint name="finger_1_proximal_joint" value="-0.4319"/>
    <joint name="finger_2_distal_joint" value="1.1944"/>
    <joint name="finger_2_proximal_joint" value="-0.4319"/>
    <joint name="knuckle" value="0"/>
    <joint name="thumb_distal_joint" value="1.1089"/>
    <joint name="thumb_proximal_joint" value="-0.2406"/>
  </hand>
  <object name="pen" href="../objects/pen/pen.gwobject.xml">
    <pose xyz="0 0 0.005" rpy="1.5707963267948966 0 0"/>
  </object>
  <environment name="table" href="../environments/table/table.urdf"/>
</world>
