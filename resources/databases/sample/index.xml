<?xml version="1.0" encoding="UTF-8"?>
<database xmlns="http://graspwright.org/xml/1" version="1" name="trident-sample" hand="../../hands/trident/trident.gwhand.xml" handName="trident" leafCapacity="32" nodeCapacity="16" splitEntries="2000" fileHeight="1">
  <metric descriptor="shape-distributions" weights="0.25 0.25 0.25 0.25 0.25 4 4 4 4 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 16 1 1 1 1 1 1"/>
  <leaf centre="1.4 0.105 0.105 0.23865731 0.75618064 0.075 0.075 0.8806789 0.4817065 0.06915283 0.15783691 0.10662842 0.085754395 0.07952881 0.07055664 0.07183838 0.06665039 0.057250977 0.0501709 0.04534912 0.04083252 0.03942871 0.028930664 0.020568848 0.009521484 0.113342285 0.11529541 0.11029053 0.10949707 0.10925293 0.110961914 0.10852051 0.22283936 0.07055664 0.067993164 0.0657959 0.09539795 0.054626465 0.04901123 0.04937744 0.07147217 0.040771484 0.042175293 0.043273926 0.057495117 0.031799316 0.030273438 0.030273438 0.046081543 0.022644043 0.022521973 0.022705078 0.038146973 0.008239746 0.0078125 0.0087890625 0.022766113 0.4 0 0 0 0 0" radius="8.122812" entries="10">
    <object name="pen" family="pen" descriptor="1.4 0.105 0.105 0.23865731 0.75618064 0.075 0.075 0.8806789 0.4817065 0.06915283 0.15783691 0.10662842 0.085754395 0.07952881 0.07055664 0.07183838 0.06665039 0.057250977 0.0501709 0.04534912 0.04083252 0.03942871 0.028930664 0.020568848 0.009521484 0.113342285 0.11529541 0.11029053 0.10949707 0.10925293 0.110961914 0.10852051 0.22283936 0.07055664 0.067993164 0.0657959 0.09539795 0.054626465 0.04901123 0.04937744 0.07147217 0.040771484 0.042175293 0.043273926 0.057495117 0.031799316 0.030273438 0.030273438 0.046081543 0.022644043 0.022521973 0.022705078 0.038146973 0.008239746 0.0078125 0.0087890625 0.022766113 0.4 0 0 0 0 0" href="../../objects/pen/pen.gwobject.xml">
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
    <object name="golf_ball" family="ball" descriptor="0.427 0.4268799 0.4268799 0.34317014 0.7550325 0.9997187 0.9997187 0.51938474 0.99901456 0.010131836 0.033813477 0.05908203 0.08270264 0.10845947 0.12884521 0.15667725 0.17584229 0.19873047 0.045715332 0 0 0 0 0 0 0.020080566 0.051452637 0.093933105 0.12194824 0.15142822 0.1685791 0.19293213 0.199646 0.034118652 0.045898438 0 0 0 0.0625 0.16278076 0.029846191 0 0 0.057678223 0.36273193 0.03741455 0.10748291 0.09954834 0 0 0 0 0 0 0 0 0 0.6 0 0 0 0 0" href="../../objects/golf_ball/golf_ball.gwobject.xml">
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
    <object name="tennis_ball" family="ball" descriptor="0.67 0.67 0.67 0.5400173 1.1875441 1 1 0.5235988 1 0.012023926 0.03363037 0.05682373 0.08154297 0.10784912 0.12750244 0.15393066 0.17449951 0.19873047 0.053466797 0 0 0 0 0 0 0.020141602 0.05822754 0.089904785 0.12554932 0.1517334 0.17285156 0.18493652 0.19665527 0.03778076 0.04284668 0 0 0 0.06311035 0.16271973 0.025817871 0 0 0.059753418 0.35577393 0.04058838 0.10949707 0.10211182 0 0 0 0 0 0 0 0 0 0.9 1 0 0 0 0" href="../../objects/tennis_ball/tennis_ball.gwobject.xml">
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
    <object name="capsule" family="capsule" descriptor="1.4 0.4 0.4 0.57758445 1.585331 0.2857143 0.2857143 0.86019796 0.6419116 0.0178833 0.061462402 0.10449219 0.14801025 0.13970947 0.08917236 0.08111572 0.0748291 0.07543945 0.072509766 0.062805176 0.041137695 0.022460938 0.007019043 0.001953125 0 0.05493164 0.06915283 0.08703613 0.10845947 0.12799072 0.13806152 0.14764404 0.26672363 0.02746582 0.03564453 0.043273926 0.0368042 0.040039062 0.06530762 0.09136963 0.16479492 0.02746582 0.041503906 0.051696777 0.091308594 0.018676758 0.037353516 0.051452637 0.08251953 0.00970459 0.014099121 0.025939941 0.03778076 0.0007324219 0.0015869141 0.002319336 0.001159668 0.5 0 0 0 0 0" href="../../objects/capsule/capsule.gwobject.xml">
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
    <object name="barbell" family="barbell" descriptor="2.6 0.6 0.6 0.6434506 1.8186448 0.23076923 0.23076923 0.28462294 0.6053672 0.035461426 0.11920166 0.16131592 0.109802246 0.048217773 0.047546387 0.04437256 0.04473877 0.04284668 0.055236816 0.0758667 0.087890625 0.070617676 0.038635254 0.01727295 0.0009765625 0.029785156 0.06390381 0.09539795 0.12213135 0.14331055 0.16491699 0.18188477 0.19866943 0.024536133 0.051635742 0.07293701 0.11437988 0.02532959 0.053466797 0.074401855 0.07330322 0.01171875 0.026306152 0.03741455 0.04522705 0.0126953125 0.029907227 0.047546387 0.057617188 0.015991211 0.047668457 0.06402588 0.072387695 0.0034179688 0.008544922 0.0119018555 0.01763916 0.7 0 0 0 0 0" href="../../objects/barbell/barbell.gwobject.xml">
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
    <object name="scissors" family="articulated" descriptor="1.45 0.46541002 0.08968447 0.2385495 1.0161406 0.3209724 0.06185136 0.22429241 0.26652235 0.06707764 0.1326294 0.12042236 0.10266113 0.090270996 0.07904053 0.070129395 0.064941406 0.056152344 0.054748535 0.046020508 0.03753662 0.03857422 0.026672363 0.0119018555 0.0012207031 0.64404297 0.0029907227 0.002380371 0.0028686523 0.0040283203 0.002746582 0.003540039 0.33740234 0.18707275 0.0012817383 0.0014648438 0.09100342 0.16790771 0.0015258789 0.0015869141 0.08862305 0.121398926 0.0008544922 0.0009765625 0.06347656 0.0871582 0.00048828125 0.0012207031 0.053222656 0.06781006 0.0008544922 0.0010986328 0.032409668 0.015686035 0.00024414062 0.0004272461 0.012207031 0.5 0 0 1 1 0" href="../../objects/scissors/scissors.urdf">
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
    <object name="hinged_box" family="articulated" descriptor="1.2 0.8 0.6 0.8320335 2.4979992 0.6666667 0.5 1 0.53651416 0.008361816 0.02923584 0.04650879 0.066467285 0.08337402 0.11004639 0.13720703 0.13256836 0.118896484 0.09527588 0.064575195 0.047546387 0.04095459 0.016052246 0.0026855469 0.00024414062 0.46496582 0 0 0 0 0 0 0.5350342 0.050842285 0 0 0.016906738 0.099487305 0 0 0.1005249 0.15863037 0 0 0.18737793 0.10870361 0 0 0.14953613 0.042663574 0 0 0.07434082 0.004638672 0 0 0.0063476562 0.5 0 0 1 1 0" href="../../objects/hinged_box/hinged_box.urdf">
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
    <object name="mug" family="mug" descriptor="1.1688818 1.0007133 0.8 0.45485073 2.402947 0.8561288 0.6844148 0.10056258 0.17327406 0.010925293 0.036376953 0.06262207 0.09301758 0.11218262 0.13861084 0.18927002 0.17523193 0.10418701 0.056762695 0.01977539 0.0010375977 0 0 0 0 0.10845947 0.0715332 0.08911133 0.08538818 0.08728027 0.09631348 0.08544922 0.37646484 0.042541504 0.022216797 0.003112793 0.017333984 0.040405273 0.041625977 0.062927246 0.12908936 0.064331055 0.08282471 0.09124756 0.22058105 0.03137207 0.027160645 0.025817871 0.09313965 0.0013427734 0.0006713867 0.00048828125 0.0017700195 0 0 0 0 0.6 0 0 0 0 0" href="../../objects/mug/mug.gwobject.xml">
      <surface friction="0.6" softness="rigid" fragile="false"/>
      <mass value="0.32"/>
      <grasp name="template" type="whole-hand" hand="trident" preshape="open">
        <wrist xyz="0.008747071693845702 0.01707137626195075 -0.1965417873270861" rotation="-0.0020963883315848176 -0.9978209916454645 -0.06594599144470771 0.9994950973291769 2.7891949365912596e-11 -0.031773423091305195 0.0317041885387764 -0.0659793045709203 0.9973171891617206"/>
        <joint name="finger_1_distal_joint" value="0"/>
        <joint name="finger_1_proximal_joint" value="0"/>
        <joint name="finger_2_distal_joint" value="0"/>
        <joint name="finger_2_proximal_joint" value="0"/>
        <joint name="knuckle" value="0"/>
        <joint name="thumb_distal_joint" value="0"/>
        <joint name="thumb_proximal_joint" value="0"/>
        <path>
          <waypoint phase="approach" time="0">
            <wrist xyz="0.015327962918892227 0.024253544406554785 -0.29606619805845763" rotation="-0.0020963883315848176 -0.9978209916454645 -0.06594599144470771 0.9994950973291769 2.7891949365912596e-11 -0.031773423091305195 0.0317041885387764 -0.0659793045709203 0.9973171891617206"/>
            <joint name="finger_1_distal_joint" value="0"/>
            <joint name="finger_1_proximal_joint" value="0"/>
            <joint name="finger_2_distal_joint" value="0"/>
            <joint name="finger_2_proximal_joint" value="0"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="0"/>
            <joint name="thumb_proximal_joint" value="0"/>
          </waypoint>
          <waypoint phase="preshape" time="1">
            <wrist xyz="0.008747071693845702 0.01707137626195075 -0.1965417873270861" rotation="-0.0020963883315848176 -0.9978209916454645 -0.06594599144470771 0.9994950973291769 2.7891949365912596e-11 -0.031773423091305195 0.0317041885387764 -0.0659793045709203 0.9973171891617206"/>
            <joint name="finger_1_distal_joint" value="0"/>
            <joint name="finger_1_proximal_joint" value="0"/>
            <joint name="finger_2_distal_joint" value="0"/>
            <joint name="finger_2_proximal_joint" value="0"/>
            <joint name="knuckle" value="0"/>
            <joint name="thumb_distal_joint" value="0"/>
            <joint name="thumb_proximal_joint" value="0"/>
          </waypoint>
          <waypoint phase="close" time="2">
            <wrist xyz="0.008747071693845702 0.01707137626195075 -0.1965417873270861" rotation="-0.0020963883315848176 -0.9978209916454645 -0.06594599144470771 0.9994950973291769 2.7891949365912596e-11 -0.031773423091305195 0.0317041885387764 -0.0659793045709203 0.9973171891617206"/>
            <joint name="finger_1_distal_joint" value="1.5707963267948966"/>
            <joint name="finger_1_proximal_joint" value="1.5707963267948966"/>
            <joint name="finger_2_distal_joint" value="1.5707963267948966"/>
            <joint name="finger_2_proximal_joint" value="1.5707963267948966"/>
            <joint name="knuckle" value="1.0471975511965976"/>
            <joint name="thumb_distal_joint" value="1.5707963267948966"/>
            <joint name="thumb_proximal_joint" value="1.5707963267948966"/>
          </waypoint>
        </path>
        <contact finger="finger_1" link="finger_1_tip" xyz="-0.039859021730476174 0.017071376263521485 0.03838309467144993" normal="0.0020963883315846953 -0.9994950973291769 -0.03170418853877641" force="2" active="true"/>
        <contact finger="finger_2" link="finger_2_tip" xyz="0.025997163718124484 0.017071376261680617 0.04273772877313067" normal="0.0020963883315846953 -0.9994950973291769 -0.03170418853877641" force="2" active="true"/>
        <contact finger="thumb" link="thumb_tip" xyz="-0.006859316380768907 -0.017071376262163634 0.03947739664180569" normal="-0.0020963883315848176 0.9994950973291769 0.0317041885387764" force="2" active="true"/>
        <algorithm name="whole-hand-thumb-active"/>
        <provenance time="2025-12-13T00:00:00Z" method="template"/>
      </grasp>
    </object>
    <object name="can" family="can" descriptor="1.01 0.66 0.66 0.70172405 1.6668607 0.65346533 0.65346533 0.7853982 0.8570739 0.00793457 0.026062012 0.045166016 0.066711426 0.08544922 0.09844971 0.12677002 0.17327881 0.11425781 0.07739258 0.06719971 0.05847168 0.043823242 0.009033203 0 0 0.1328125 0.07116699 0.06756592 0.072509766 0.07537842 0.068847656 0.072265625 0.43945312 0.03729248 0.0138549805 0 0.011413574 0.038208008 0.03149414 0.041381836 0.0869751 0.04510498 0.050231934 0.06323242 0.21063232 0.044067383 0.034484863 0.032836914 0.12658691 0.036743164 0.009887695 0.0067749023 0.07421875 0.0025634766 0.00012207031 0 0.0018920898 0.4 0 0 0 0 0" href="../../objects/can/can.gwobject.xml">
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
    <object name="box" family="box" descriptor="1.1 0.7 0.45 0.7023729 1.7776389 0.6363636 0.4090909 1 0.75497496 0.009155273 0.026062012 0.044006348 0.061706543 0.08392334 0.11895752 0.12133789 0.11340332 0.12487793 0.09033203 0.068725586 0.05102539 0.044921875 0.03338623 0.0075683594 0.00061035156 0.3673706 0 0 0 0 0 0 0.6326294 0.041381836 0 0 0.0211792 0.074035645 0 0 0.12359619 0.11315918 0 0 0.2052002 0.08947754 0 0 0.17401123 0.03643799 0 0 0.09375 0.012878418 0 0 0.014892578 0.5 0 0 0 0 0" href="../../objects/box/box.gwobject.xml">
      <mass value="0.15"/>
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
  </leaf>
</database>
