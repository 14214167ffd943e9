<?xml version="1.0" encoding="UTF-8"?>
<database xmlns="http://graspwright.org/xml/1" version="3" hand="../../work/main/resources/hands/trident/trident.gwhand.xml" handName="trident" leafCapacity="64" nodeCapacity="16" splitEntries="2000" fileHeight="1">
  <metric descriptor="shape-distributions" weights="0.25 0.25 0.25 0.25 0.25 4 4 4 4 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 1 1 1 1 1 1"/>
  <leaf centre="1.4 0.105 0.105 0.23865731 0.75618064 0.075 0.075 0.8806789 0.4817065 0.06915283 0.15783691 0.10662842 0.085754395 0.07952881 0.07055664 0.07183838 0.06665039 0.057250977 0.0501709 0.04534912 0.04083252 0.03942871 0.028930664 0.020568848 0.009521484 0.113342285 0.11529541 0.11029053 0.10949707 0.10925293 0.110961914 0.10852051 0.22283936 0.07055664 0.067993164 0.0657959 0.09539795 0.054626465 0.04901123 0.04937744 0.07147217 0.040771484 0.042175293 0.043273926 0.057495117 0.031799316 0.030273438 0.030273438 0.046081543 0.022644043 0.022521973 0.022705078 0.038146973 0.008239746 0.0078125 0.0087890625 0.022766113 0.4 0 0 0 0 0" radius="6.885907" radii="0.6730377 2.904032 1.0670017 0.9522764 1.5307691 0.20000002 0" entries="3">
    <object name="pen" descriptor="1.4 0.105 0.105 0.23865731 0.75618064 0.075 0.075 0.8806789 0.4817065 0.06915283 0.15783691 0.10662842 0.085754395 0.07952881 0.07055664 0.07183838 0.06665039 0.057250977 0.0501709 0.04534912 0.04083252 0.03942871 0.028930664 0.020568848 0.009521484 0.113342285 0.11529541 0.11029053 0.10949707 0.10925293 0.110961914 0.10852051 0.22283936 0.07055664 0.067993164 0.0657959 0.09539795 0.054626465 0.04901123 0.04937744 0.07147217 0.040771484 0.042175293 0.043273926 0.057495117 0.031799316 0.030273438 0.030273438 0.046081543 0.022644043 0.022521973 0.022705078 0.038146973 0.008239746 0.0078125 0.0087890625 0.022766113 0.4 0 0 0 0 0" href="../../work/main/resources/objects/pen/pen.gwobject.xml">
      <surface friction="0.4" softness="rigid" fragile="false"/>
      <mass value="0.015"/>
      <grasp name="template" type="fingertip" hand="trident" preshape="open">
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
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="1.5707963267948966"/>
            <joint name="thumb_proximal_joint" value="1.5707963267948966"/>
          </waypoint>
        </path>
        <contact finger="finger_1" link="finger_1_tip" xyz="0.000542690066446222 -0.017071376262380856 -0.022489383215369058" normal="-0.03177342309404055 0.9994950973290899 -1.2246467991473532e-16" force="2" active="true"/>
        <contact finger="finger_2" link="finger_2_tip" xyz="0.000542690066446222 -0.017071376262380856 0.043510616784630946" normal="-0.03177342309404055 0.9994950973290899 -1.2246467991473532e-16" force="2" active="true"/>
        <contact finger="thumb" link="thumb_tip" xyz="-0.0005426900664461942 0.017071376262380856 0.010510616784630942" normal="0.03177342309404055 -0.9994950973290899 0" force="2" active="true"/>
        <algorithm name="fingertip-cylindrical"/>
        <provenance time="2026-12-25T02:59:33Z" method="template"/>
      </grasp>
    </object>
    <object name="golf_ball" descriptor="0.427 0.4268799 0.4268799 0.34317014 0.7550325 0.9997187 0.9997187 0.51938474 0.99901456 0.010131836 0.033813477 0.05908203 0.08270264 0.10845947 0.12884521 0.15667725 0.17584229 0.19873047 0.045715332 0 0 0 0 0 0 0.020080566 0.051452637 0.093933105 0.12194824 0.15142822 0.1685791 0.19293213 0.199646 0.034118652 0.045898438 0 0 0 0.0625 0.16278076 0.029846191 0 0 0.057678223 0.36273193 0.03741455 0.10748291 0.09954834 0 0 0 0 0 0 0 0 0 0.6 0 0 0 0 0" href="../../work/main/resources/objects/golf_ball/golf_ball.gwobject.xml">
      <surface friction="0.6" softness="rigid" fragile="false"/>
      <mass value="0.0459"/>
      <grasp name="template" type="fingertip" hand="trident" preshape="open">
        <wrist xyz="0.003836666666666665 -1.4647293696405197e-18 -0.23749999999999996"/>
        <joint name="finger_1_distal_joint" value="0"/>
        <joint name="finger_1_proximal_joint" value="0"/>
        <joint name="finger_2_distal_joint" value="0"/>
        <joint name="finger_2_proximal_joint" value="0"/>
        <joint name="knuckle" value="0"/>
        <joint name="thumb_distal_joint" value="0"/>
        <joint name="thumb_proximal_joint" value="0"/>
        <path>
          <waypoint phase="approach" time="0">
            <wrist xyz="0.005451894518595478 -1.4647293696405197e-18 -0.337486954343986"/>
            <joint name="finger_1_distal_joint" value="0"/>
            <joint name="finger_1_proximal_joint" value="0"/>
            <joint name="finger_2_distal_joint" value="0"/>
            <joint name="finger_2_proximal_joint" value="0"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="0"/>
            <joint name="thumb_proximal_joint" value="0"/>
          </waypoint>
          <waypoint phase="preshape" time="1">
            <wrist xyz="0.003836666666666665 -1.4647293696405197e-18 -0.23749999999999996"/>
            <joint name="finger_1_distal_joint" value="0"/>
            <joint name="finger_1_proximal_joint" value="0"/>
            <joint name="finger_2_distal_joint" value="0"/>
            <joint name="finger_2_proximal_joint" value="0"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="0"/>
            <joint name="thumb_proximal_joint" value="0"/>
          </waypoint>
          <waypoint phase="close" time="2">
            <wrist xyz="0.003836666666666665 -1.4647293696405197e-18 -0.23749999999999996"/>
            <joint name="finger_1_distal_joint" value="1.5707963267948966"/>
            <joint name="finger_1_proximal_joint" value="1.5707963267948966"/>
            <joint name="finger_2_distal_joint" value="1.5707963267948966"/>
            <joint name="finger_2_proximal_joint" value="1.5707963267948966"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="1.5707963267948966"/>
            <joint name="thumb_proximal_joint" value="1.5707963267948966"/>
          </waypoint>
        </path>
        <contact finger="finger_1" link="finger_1_tip" xyz="0.011386666666666666 0.033 2.7755575615628914e-17" normal="-1 1.2246467991473532e-16 0" force="2" active="true"/>
        <contact finger="finger_2" link="finger_2_tip" xyz="0.011386666666666666 -0.033 2.7755575615628914e-17" normal="-1 1.2246467991473532e-16 0" force="2" active="true"/>
        <contact finger="thumb" link="thumb_tip" xyz="-0.022773333333333333 -1.4647293696405197e-18 2.7755575615628914e-17" normal="1 0 0" force="2" active="true"/>
        <algorithm name="fingertip-spherical"/>
        <provenance time="2026-12-25T02:59:33Z" method="template"/>
      </grasp>
    </object>
    <object name="can" descriptor="1.01 0.66 0.66 0.70172405 1.6668607 0.65346533 0.65346533 0.7853982 0.8570739 0.00793457 0.026062012 0.045166016 0.066711426 0.08544922 0.09844971 0.12677002 0.17327881 0.11425781 0.07739258 0.06719971 0.05847168 0.043823242 0.009033203 0 0 0.1328125 0.07116699 0.06756592 0.072509766 0.07537842 0.068847656 0.072265625 0.43945312 0.03729248 0.0138549805 0 0.011413574 0.038208008 0.03149414 0.041381836 0.0869751 0.04510498 0.050231934 0.06323242 0.21063232 0.044067383 0.034484863 0.032836914 0.12658691 0.036743164 0.009887695 0.0067749023 0.07421875 0.0025634766 0.00012207031 0 0.0018920898 0.4 0 0 0 0 0" href="../../work/main/resources/objects/can/can.gwobject.xml">
      <surface friction="0.4" softness="rigid" fragile="false"/>
      <mass value="0.35"/>
      <grasp name="template" type="whole-hand" hand="trident" preshape="open">
        <wrist xyz="-0.23707728489357263 -0.017071376262380856 0" rotation="0.03177342309404055 0 0.9994950973290899 -0.9994950973290899 0 0.03177342309404055 0 -1 0"/>
        <joint name="finger_1_distal_joint" value="0"/>
        <joint name="finger_1_proximal_joint" value="0"/>
        <joint name="finger_2_distal_joint" value="0"/>
        <joint name="finger_2_proximal_joint" value="0"/>
        <joint name="knuckle" value="0"/>
        <joint name="thumb_distal_joint" value="0"/>
        <joint name="thumb_proximal_joint" value="0"/>
        <path>
          <waypoint phase="approach" time="0">
            <wrist xyz="-0.33681903372894606 -0.024253544407257858 0" rotation="0.03177342309404055 0 0.9994950973290899 -0.9994950973290899 0 0.03177342309404055 0 -1 0"/>
            <joint name="finger_1_distal_joint" value="0"/>
            <joint name="finger_1_proximal_joint" value="0"/>
            <joint name="finger_2_distal_joint" value="0"/>
            <joint name="finger_2_proximal_joint" value="0"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="0"/>
            <joint name="thumb_proximal_joint" value="0"/>
          </waypoint>
          <waypoint phase="preshape" time="1">
            <wrist xyz="-0.23707728489357263 -0.017071376262380856 0" rotation="0.03177342309404055 0 0.9994950973290899 -0.9994950973290899 0 0.03177342309404055 0 -1 0"/>
            <joint name="finger_1_distal_joint" value="0"/>
            <joint name="finger_1_proximal_joint" value="0"/>
            <joint name="finger_2_distal_joint" value="0"/>
            <joint name="finger_2_proximal_joint" value="0"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="0"/>
            <joint name="thumb_proximal_joint" value="0"/>
          </waypoint>
          <waypoint phase="close" time="2">
            <wrist xyz="-0.23707728489357263 -0.017071376262380856 0" rotation="0.03177342309404055 0 0.9994950973290899 -0.9994950973290899 0 0.03177342309404055 0 -1 0"/>
            <joint name="finger_1_distal_joint" value="1.5707963267948966"/>
            <joint name="finger_1_proximal_joint" value="1.5707963267948966"/>
            <joint name="finger_2_distal_joint" value="1.5707963267948966"/>
            <joint name="finger_2_proximal_joint" value="1.5707963267948966"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="1.5707963267948966"/>
            <joint name="thumb_proximal_joint" value="1.5707963267948966"/>
          </waypoint>
        </path>
        <contact finger="finger_1" link="finger_1_tip" xyz="0.000542690066446222 -0.017071376262380856 -0.033" normal="-0.03177342309404055 0.9994950973290899 -1.2246467991473532e-16" force="2" active="true"/>
        <contact finger="finger_2" link="finger_2_tip" xyz="0.000542690066446222 -0.017071376262380856 0.033" normal="-0.03177342309404055 0.9994950973290899 -1.2246467991473532e-16" force="2" active="true"/>
        <contact finger="thumb" link="thumb_tip" xyz="-0.0005426900664461942 0.017071376262380856 0" normal="0.03177342309404055 -0.9994950973290899 0" force="2" active="true"/>
        <algorithm name="whole-hand-thumb-active"/>
        <provenance time="2026-12-25T02:59:33Z" method="template"/>
      </grasp>
    </object>
  </leaf>
</database>
