<?xml version="1.0" encoding="UTF-8"?>
<grasp xmlns="http://graspwright.org/xml/1" version="3" name="template" type="fingertip" hand="trident" preshape="open">
  <hand href="../../../../resources/hands/trident/trident.gwhand.xml"/>
  <object href="../../../../resources/objects/pen/pen.gwobject.xml"/>
  <wrist xyz="-0.23707728489357263 -0.017071376262380856 0.010510616784630942" rotation="0.03177342309404055 0 0.9994950973290899 -0.9994950973290899 0 0.03177342309404055 0 -1 0"/>
  <joint name="finger_1_distal_joint" value="0"/>
  <joint name="finger_1_proximal_joint" value="0"/>
  <joint name="finger_2_distal_joint" value="0"/>
  <joint name="finger_2_proximal_joint" value="0"/>
  <joint name="knuckle" value="0"/>
  <joint name="thumb_distal_joint" value="0"/>
  <joint name="thumb_proximal_joint" value="0"/>
  <path>
    <waypoint phase="approach" time="0">
      <wrist xyz="-0.33681903372894606 -0.024253544407257858 0.010510616784630942" rotation="0.03177342309404055 0 0.9994950973290899 -0.9994950973290899 0 0.03177342309404055 0 -1 0"/>
      <joint name="finger_1_distal_joint" value="0"/>
      <joint name="finger_1_proximal_joint" value="0"/>
      <joint name="finger_2_distal_joint" value="0"/>
      <joint name="finger_2_proximal_joint" value="0"/>
      <joint name="knuckle" value="0"/>
      <joint name="thumb_distal_joint" value="0"/>
      <joint name="thumb_proximal_joint" value="0"/>
    </waypoint>
    <waypoint phase="preshape" time="1">
      <wrist xyz="-0.23707728489357263 -0.017071376262380856 0.010510616784630942" rotation="0.03177342309404055 0 0.9994950973290899 -0.9994950973290899 0 0.03177342309404055 0 -1 0"/>
      <joint name="finger_1_distal_joint" value="0"/>
      <joint name="finger_1_proximal_joint" value="0"/>
      <joint name="finger_2_distal_joint" value="0"/>
      <joint name="finger_2_proximal_joint" value="0"/>
      <joint name="knuckle" value="0"/>
      <joint name="thumb_distal_joint" value="0"/>
      <joint name="thumb_proximal_joint" value="0"/>
    </waypoint>
    <waypoint phase="close" time="2">
      <wrist xyz="-0.23707728489357263 -0.017071376262380856 0.010510616784630942" rotation="0.03177342309404055 0 0.9994950973290899 -0.9994950973290899 0 0.03177342309404055 0 -1 0"/>
      <joint name="finger_1_distal_joint" value="1.5707963267948966"/>
      <joint name="finger_1_proximal_joint" value="1.5707963267948966"/>
      <joint name="finger_2_distal_joint" value="1.5707963267948966"/>
      <joint name="finger_2_proximal_joint" value="1.5707963267948966"/>
      <joint name="knuckle" value="1.0471975511965976"/>
      <joint name="thumb_distal_joint" value="1.5707963267948966"/>
      <joint name="thumb_proximal_joint" value="1.5707963267948966"/>
    </waypoint>
  </path>
  <contact finger="finger_1" link="finger_1_tip" xyz="0.0003224776438619876 -0.004989589980069427 -0.022119805663592267" normal="-0.06449552877239752 0.9979179960138853 0" force="2" active="true"/>
  <contact finger="finger_2" link="finger_2_tip" xyz="0.0005146575690960825 -0.005224713158305642 0.04425173410181005" normal="-0.09803001316115857 0.9951834587248841 0" force="2" active="true"/>
  <contact finger="thumb" link="thumb_tip" xyz="8.968586614406971e-05 0.004999195579832218 0.009644538131306031" normal="-0.017937173228813944 -0.9998391159664437 0" force="2" active="true"/>
  <algorithm name="fingertip-cylindrical"/>
  <provenance time="2026-12-25T02:59:32Z" method="retrieved" note="from 'pen' at distance 0.000, frame x+ y+ z+, fit 12.0 mm"/>
</grasp>
