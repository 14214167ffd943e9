<?xml version="1.0" encoding="UTF-8"?>
<!-- The trident hand: what Graspwright needs beyond its URDF. Pads face each finger's local +x. -->
<handDescription xmlns="http://graspwright.org/xml/1" version="1" name="trident" urdf="trident.urdf" palm="palm">
  <finger name="finger_1" tip="finger_1_tip" weight="1" maxForce="10">
    <contact xyz="0.0115 0 -0.0115" normal="1 0 0"/>
  </finger>
  <finger name="finger_2" tip="finger_2_tip" weight="1" maxForce="10">
    <contact xyz="0.0115 0 -0.0115" normal="1 0 0"/>
  </finger>
  <finger name="thumb" tip="thumb_tip" thumb="true" weight="1.5" maxForce="15">
    <contact xyz="0.0115 0 -0.0115" normal="1 0 0"/>
  </finger>
  <preshape name="open"/>
  <preshape name="pen-pinch">
    <joint name="finger_1_distal_joint" value="1.1944"/>
    <joint name="finger_1_proximal_joint" value="-0.4319"/>
    <joint name="finger_2_distal_joint" value="1.1944"/>
    <joint name="finger_2_proximal_joint" value="-0.4319"/>
    <joint name="thumb_distal_joint" value="1.1089"/>
    <joint name="thumb_proximal_joint" value="-0.2406"/>
  </preshape>
  <preshape name="spherical">
    <joint name="knuckle" value="1.0471975511965976"/>
    <joint name="finger_1_distal_joint" value="0.5"/>
    <joint name="finger_1_proximal_joint" value="0.3"/>
    <joint name="finger_2_distal_joint" value="0.5"/>
    <joint name="finger_2_proximal_joint" value="0.3"/>
    <joint name="thumb_distal_joint" value="0.5"/>
    <joint name="thumb_proximal_joint" value="0.3"/>
  </preshape>
</handDescription>
