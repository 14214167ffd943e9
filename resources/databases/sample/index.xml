<?xml version="1.0" encoding="UTF-8"?>
<database xmlns="http://graspwright.org/xml/1" version="1" name="trident-sample" hand="../../hands/trident/trident.gwhand.xml" handName="trident" leafCapacity="32" nodeCapacity="16" splitEntries="2000" fileHeight="1">
  <metric descriptor="extents-d2" weights="1 1 1 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4"/>
  <leaf centre="1.4 0.105 0.105 0.0736084 0.17150879 0.10632324 0.08215332 0.07080078 0.07775879 0.067871094 0.06201172 0.05517578 0.052124023 0.04736328 0.04638672 0.033813477 0.026855469 0.01940918 0.0068359375" radius="1.4098346" entries="7">
    <object name="pen" family="pen" descriptor="1.4 0.105 0.105 0.0736084 0.17150879 0.10632324 0.08215332 0.07080078 0.07775879 0.067871094 0.06201172 0.05517578 0.052124023 0.04736328 0.04638672 0.033813477 0.026855469 0.01940918 0.0068359375" href="../../objects/pen/pen.gwobject.xml">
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
            <joint name="knuckle" value="1.0471975511965976"/>
            <joint name="thumb_distal_joint" value="1.5707963267948966"/>
            <joint name="thumb_proximal_joint" value="1.5707963267948966"/>
          </waypoint>
        </path>
        <contact finger="finger_1" link="finger_1_tip" xyz="0.000542690066446222 -0.017071376262380856 -0.022489383215369058" normal="-0.03177342309404055 0.9994950973290899 -1.2246467991473532e-16" force="2" active="true"/>
        <contact finger="finger_2" link="finger_2_tip" xyz="0.000542690066446222 -0.017071376262380856 0.043510616784630946" normal="-0.03177342309404055 0.9994950973290899 -1.2246467991473532e-16" force="2" active="true"/>
        <contact finger="thumb" link="thumb_tip" xyz="-0.0005426900664461942 0.017071376262380856 0.010510616784630942" normal="0.03177342309404055 -0.9994950973290899 0" force="2" active="true"/>
        <algorithm name="fingertip-cylindrical"/>
        <provenance time="2025-12-13T00:00:00Z" method="template"/>
      </grasp>
    </object>
    <object name="golf_ball" family="ball" descriptor="0.427 0.4268799 0.4268799 0.014038086 0.036987305 0.05859375 0.07861328 0.107421875 0.13122559 0.15246582 0.17297363 0.2055664 0.042114258 0 0 0 0 0 0" href="../../objects/golf_ball/golf_ball.gwobject.xml">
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
            <joint name="knuckle" value="1.0471975511965976"/>
            <joint name="thumb_distal_joint" value="1.5707963267948966"/>
            <joint name="thumb_proximal_joint" value="1.5707963267948966"/>
          </waypoint>
        </path>
        <contact finger="finger_1" link="finger_1_tip" xyz="0.011386666666666666 0.033 2.7755575615628914e-17" normal="-1 1.2246467991473532e-16 0" force="2" active="true"/>
        <contact finger="finger_2" link="finger_2_tip" xyz="0.011386666666666666 -0.033 2.7755575615628914e-17" normal="-1 1.2246467991473532e-16 0" force="2" active="true"/>
        <contact finger="thumb" link="thumb_tip" xyz="-0.022773333333333333 -1.4647293696405197e-18 2.7755575615628914e-17" normal="1 0 0" force="2" active="true"/>
        <algorithm name="fingertip-spherical"/>
        <provenance time="2025-12-13T00:00:00Z" method="template"/>
      </grasp>
    </object>
    <object name="tennis_ball" family="ball" descriptor="0.67 0.67 0.67 0.01184082 0.033569336 0.059692383 0.079589844 0.1081543 0.13024902 0.15332031 0.17358398 0.19946289 0.05053711 0 0 0 0 0 0" href="../../objects/tennis_ball/tennis_ball.gwobject.xml">
      <surface friction="0.9" softness="soft" stiffness="20000" fragile="false"/>
      <mass value="0.058"/>
      <grasp name="template" type="whole-hand" hand="trident" preshape="open">
        <wrist xyz="0.0038366666666666653 0 -0.23749999999999996"/>
        <joint name="finger_1_distal_joint" value="0"/>
        <joint name="finger_1_proximal_joint" value="0"/>
        <joint name="finger_2_distal_joint" value="0"/>
        <joint name="finger_2_proximal_joint" value="0"/>
        <joint name="knuckle" value="0"/>
        <joint name="thumb_distal_joint" value="0"/>
        <joint name="thumb_proximal_joint" value="0"/>
        <path>
          <waypoint phase="approach" time="0">
            <wrist xyz="0.005451894518595479 0 -0.337486954343986"/>
            <joint name="finger_1_distal_joint" value="0"/>
            <joint name="finger_1_proximal_joint" value="0"/>
            <joint name="finger_2_distal_joint" value="0"/>
            <joint name="finger_2_proximal_joint" value="0"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="0"/>
            <joint name="thumb_proximal_joint" value="0"/>
          </waypoint>
          <waypoint phase="preshape" time="1">
            <wrist xyz="0.0038366666666666653 0 -0.23749999999999996"/>
            <joint name="finger_1_distal_joint" value="0"/>
            <joint name="finger_1_proximal_joint" value="0"/>
            <joint name="finger_2_distal_joint" value="0"/>
            <joint name="finger_2_proximal_joint" value="0"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="0"/>
            <joint name="thumb_proximal_joint" value="0"/>
          </waypoint>
          <waypoint phase="close" time="2">
            <wrist xyz="0.0038366666666666653 0 -0.23749999999999996"/>
            <joint name="finger_1_distal_joint" value="1.5707963267948966"/>
            <joint name="finger_1_proximal_joint" value="1.5707963267948966"/>
            <joint name="finger_2_distal_joint" value="1.5707963267948966"/>
            <joint name="finger_2_proximal_joint" value="1.5707963267948966"/>
            <joint name="knuckle" value="1.0471975511965976"/>
            <joint name="thumb_distal_joint" value="1.5707963267948966"/>
            <joint name="thumb_proximal_joint" value="1.5707963267948966"/>
          </waypoint>
        </path>
        <contact finger="finger_1" link="finger_1_tip" xyz="0.011386666666666666 0.033 2.7755575615628914e-17" normal="-1 1.2246467991473532e-16 0" force="2" active="true"/>
        <contact finger="finger_2" link="finger_2_tip" xyz="0.011386666666666666 -0.033 2.7755575615628914e-17" normal="-1 1.2246467991473532e-16 0" force="2" active="true"/>
        <contact finger="thumb" link="thumb_tip" xyz="-0.022773333333333333 0 2.7755575615628914e-17" normal="1 0 0" force="2" active="true"/>
        <algorithm name="fingertip-spherical"/>
        <provenance time="2025-12-13T00:00:00Z" method="template"/>
      </grasp>
    </object>
    <object name="capsule" family="capsule" descriptor="1.4 0.4 0.4 0.016845703 0.06213379 0.103881836 0.14978027 0.14477539 0.09423828 0.080444336 0.072753906 0.068359375 0.07104492 0.06555176 0.037719727 0.02331543 0.00793457 0.0012207031 0" href="../../objects/capsule/capsule.gwobject.xml">
      <mass value="0.12"/>
      <grasp name="template" type="fingertip" hand="trident" preshape="open">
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
            <joint name="knuckle" value="1.0471975511965976"/>
            <joint name="thumb_distal_joint" value="1.5707963267948966"/>
            <joint name="thumb_proximal_joint" value="1.5707963267948966"/>
          </waypoint>
        </path>
        <contact finger="finger_1" link="finger_1_tip" xyz="0.000542690066446222 -0.017071376262380856 -0.033" normal="-0.03177342309404055 0.9994950973290899 -1.2246467991473532e-16" force="2" active="true"/>
        <contact finger="finger_2" link="finger_2_tip" xyz="0.000542690066446222 -0.017071376262380856 0.033" normal="-0.03177342309404055 0.9994950973290899 -1.2246467991473532e-16" force="2" active="true"/>
        <contact finger="thumb" link="thumb_tip" xyz="-0.0005426900664461942 0.017071376262380856 0" normal="0.03177342309404055 -0.9994950973290899 0" force="2" active="true"/>
        <algorithm name="fingertip-cylindrical"/>
        <provenance time="2025-12-13T00:00:00Z" method="template"/>
      </grasp>
    </object>
    <object name="barbell" family="barbell" descriptor="2.6 0.6 0.6 0.031982422 0.12121582 0.15930176 0.115478516 0.05041504 0.04296875 0.04309082 0.045776367 0.045410156 0.060058594 0.07751465 0.08154297 0.068237305 0.040161133 0.015991211 0.0008544922" href="../../objects/barbell/barbell.gwobject.xml">
      <surface friction="0.7" softness="rigid" fragile="false"/>
      <mass value="0.5"/>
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
            <joint name="knuckle" value="1.0471975511965976"/>
            <joint name="thumb_distal_joint" value="1.5707963267948966"/>
            <joint name="thumb_proximal_joint" value="1.5707963267948966"/>
          </waypoint>
        </path>
        <contact finger="finger_1" link="finger_1_tip" xyz="0.000542690066446222 -0.017071376262380856 -0.033" normal="-0.03177342309404055 0.9994950973290899 -1.2246467991473532e-16" force="2" active="true"/>
        <contact finger="finger_2" link="finger_2_tip" xyz="0.000542690066446222 -0.017071376262380856 0.033" normal="-0.03177342309404055 0.9994950973290899 -1.2246467991473532e-16" force="2" active="true"/>
        <contact finger="thumb" link="thumb_tip" xyz="-0.0005426900664461942 0.017071376262380856 0" normal="0.03177342309404055 -0.9994950973290899 0" force="2" active="true"/>
        <algorithm name="whole-hand-thumb-active"/>
        <provenance time="2025-12-13T00:00:00Z" method="template"/>
      </grasp>
    </object>
    <object name="scissors" family="articulated" descriptor="1.45 0.46541002 0.08968447 0.068725586 0.12780762 0.11828613 0.10046387 0.09313965 0.084106445 0.072265625 0.06384277 0.060546875 0.05078125 0.04663086 0.041748047 0.034423828 0.026245117 0.009643555 0.0013427734" href="../../objects/scissors/scissors.urdf">
      <mass value="0.06"/>
      <grasp name="template" type="fingertip" hand="trident" preshape="open">
        <wrist xyz="-0.001242664493033813 0.017071376262380856 -0.23532728489357263" rotation="0 -1 0 0.9994950973290899 0 -0.03177342309404055 0.03177342309404055 0 0.9994950973290899"/>
        <joint name="finger_1_distal_joint" value="0"/>
        <joint name="finger_1_proximal_joint" value="0"/>
        <joint name="finger_2_distal_joint" value="0"/>
        <joint name="finger_2_proximal_joint" value="0"/>
        <joint name="knuckle" value="0"/>
        <joint name="thumb_distal_joint" value="0"/>
        <joint name="thumb_proximal_joint" value="0"/>
        <path>
          <waypoint phase="approach" time="0">
            <wrist xyz="-0.001242664493033813 0.024253544407257858 -0.33506903372894603" rotation="0 -1 0 0.9994950973290899 0 -0.03177342309404055 0.03177342309404055 0 0.9994950973290899"/>
            <joint name="finger_1_distal_joint" value="0"/>
            <joint name="finger_1_proximal_joint" value="0"/>
            <joint name="finger_2_distal_joint" value="0"/>
            <joint name="finger_2_proximal_joint" value="0"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="0"/>
            <joint name="thumb_proximal_joint" value="0"/>
          </waypoint>
          <waypoint phase="preshape" time="1">
            <wrist xyz="-0.001242664493033813 0.017071376262380856 -0.23532728489357263" rotation="0 -1 0 0.9994950973290899 0 -0.03177342309404055 0.03177342309404055 0 0.9994950973290899"/>
            <joint name="finger_1_distal_joint" value="0"/>
            <joint name="finger_1_proximal_joint" value="0"/>
            <joint name="finger_2_distal_joint" value="0"/>
            <joint name="finger_2_proximal_joint" value="0"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="0"/>
            <joint name="thumb_proximal_joint" value="0"/>
          </waypoint>
          <waypoint phase="close" time="2">
            <wrist xyz="-0.001242664493033813 0.017071376262380856 -0.23532728489357263" rotation="0 -1 0 0.9994950973290899 0 -0.03177342309404055 0.03177342309404055 0 0.9994950973290899"/>
            <joint name="finger_1_distal_joint" value="1.5707963267948966"/>
            <joint name="finger_1_proximal_joint" value="1.5707963267948966"/>
            <joint name="finger_2_distal_joint" value="1.5707963267948966"/>
            <joint name="finger_2_proximal_joint" value="1.5707963267948966"/>
            <joint name="knuckle" value="1.0471975511965976"/>
            <joint name="thumb_distal_joint" value="1.5707963267948966"/>
            <joint name="thumb_proximal_joint" value="1.5707963267948966"/>
          </waypoint>
        </path>
        <contact finger="finger_1" link="finger_1_tip" xyz="-0.034242664493033814 0.017071376262380856 0.0022926900664462235" normal="-1.2246467991473532e-16 -0.9994950973290899 -0.03177342309404055" force="2" active="true"/>
        <contact finger="finger_2" link="finger_2_tip" xyz="0.03175733550696619 0.017071376262380856 0.0022926900664462235" normal="-1.2246467991473532e-16 -0.9994950973290899 -0.03177342309404055" force="2" active="true"/>
        <contact finger="thumb" link="thumb_tip" xyz="-0.001242664493033813 -0.017071376262380856 0.0012073099335538073" normal="0 0.9994950973290899 0.03177342309404055" force="2" active="true"/>
        <algorithm name="fingertip-cylindrical"/>
        <provenance time="2025-12-13T00:00:00Z" method="template"/>
      </grasp>
    </object>
    <object name="hinged_box" family="articulated" descriptor="1.2 0.8 0.6 0.010131836 0.026000977 0.045410156 0.06359863 0.07922363 0.10217285 0.14416504 0.13098145 0.13623047 0.092163086 0.0670166 0.05029297 0.03491211 0.015136719 0.002319336 0.00024414062" href="../../objects/hinged_box/hinged_box.urdf">
      <mass value="0.23"/>
      <grasp name="template" type="whole-hand" hand="trident" preshape="open">
        <wrist xyz="0 0.017071376262380856 -0.20707728489357263" rotation="0 -1 0 0.9994950973290899 0 -0.03177342309404055 0.03177342309404055 0 0.9994950973290899"/>
        <joint name="finger_1_distal_joint" value="0"/>
        <joint name="finger_1_proximal_joint" value="0"/>
        <joint name="finger_2_distal_joint" value="0"/>
        <joint name="finger_2_proximal_joint" value="0"/>
        <joint name="knuckle" value="0"/>
        <joint name="thumb_distal_joint" value="0"/>
        <joint name="thumb_proximal_joint" value="0"/>
        <path>
          <waypoint phase="approach" time="0">
            <wrist xyz="0 0.024253544407257858 -0.30681903372894603" rotation="0 -1 0 0.9994950973290899 0 -0.03177342309404055 0.03177342309404055 0 0.9994950973290899"/>
            <joint name="finger_1_distal_joint" value="0"/>
            <joint name="finger_1_proximal_joint" value="0"/>
            <joint name="finger_2_distal_joint" value="0"/>
            <joint name="finger_2_proximal_joint" value="0"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="0"/>
            <joint name="thumb_proximal_joint" value="0"/>
          </waypoint>
          <waypoint phase="preshape" time="1">
            <wrist xyz="0 0.017071376262380856 -0.20707728489357263" rotation="0 -1 0 0.9994950973290899 0 -0.03177342309404055 0.03177342309404055 0 0.9994950973290899"/>
            <joint name="finger_1_distal_joint" value="0"/>
            <joint name="finger_1_proximal_joint" value="0"/>
            <joint name="finger_2_distal_joint" value="0"/>
            <joint name="finger_2_proximal_joint" value="0"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="0"/>
            <joint name="thumb_proximal_joint" value="0"/>
          </waypoint>
          <waypoint phase="close" time="2">
            <wrist xyz="0 0.017071376262380856 -0.20707728489357263" rotation="0 -1 0 0.9994950973290899 0 -0.03177342309404055 0.03177342309404055 0 0.9994950973290899"/>
            <joint name="finger_1_distal_joint" value="1.5707963267948966"/>
            <joint name="finger_1_proximal_joint" value="1.5707963267948966"/>
            <joint name="finger_2_distal_joint" value="1.5707963267948966"/>
            <joint name="finger_2_proximal_joint" value="1.5707963267948966"/>
            <joint name="knuckle" value="1.0471975511965976"/>
            <joint name="thumb_distal_joint" value="1.5707963267948966"/>
            <joint name="thumb_proximal_joint" value="1.5707963267948966"/>
          </waypoint>
        </path>
        <contact finger="finger_1" link="finger_1_tip" xyz="-0.033 0.017071376262380856 0.03054269006644622" normal="-1.2246467991473532e-16 -0.9994950973290899 -0.03177342309404055" force="2" active="true"/>
        <contact finger="finger_2" link="finger_2_tip" xyz="0.033 0.017071376262380856 0.03054269006644622" normal="-1.2246467991473532e-16 -0.9994950973290899 -0.03177342309404055" force="2" active="true"/>
        <contact finger="thumb" link="thumb_tip" xyz="0 -0.017071376262380856 0.029457309933553805" normal="0 0.9994950973290899 0.03177342309404055" force="2" active="true"/>
        <algorithm name="whole-hand-thumb-active"/>
        <provenance time="2025-12-13T00:00:00Z" method="template"/>
      </grasp>
    </object>
  </leaf>
</database>
