<?xml version="1.0" encoding="UTF-8"?>
<!-- A supervisor's fingertip grasp of the YCB golf ball with the Schunk SDH (both in the shared
     data): the palm 21 cm below the ball's centre and 6 mm to the side, the fingers spread 60
     degrees and straight. `graspwright refine` closes and refines it. -->
<grasp xmlns="http://graspwright.org/xml/1" version="1" name="sdh golf ball" type="fingertip" hand="schunk_sdh">
  <wrist xyz="0.006 0 -0.21"/>
  <joint name="sdh_knuckle_joint" value="1.047"/>
  <provenance author="tests" method="supervised"/>
</grasp>
