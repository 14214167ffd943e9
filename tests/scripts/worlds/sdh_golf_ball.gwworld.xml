<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's hand under the YCB golf ball, both from the shared data beside the project; the
     palm 21 cm below the ball's centre and 6 mm off to the side, the fingers spread 60 degrees. -->
<world xmlns="http://graspwright.org/xml/1" version="1" name="sdh_golf_ball">
  <hand name="sdh" href="../../../../shared/data/hands/schunk_sdh/schunk_description/urdf/sdh/sdh_expanded.urdf">
    <pose xyz="0.006 0 -0.21"/>
    <joint name="sdh_knuckle_joint" value="1.047"/>
  </hand>
  <object name="golf_ball" href="../../../../shared/data/objects/golf_ball_ycb058/model.urdf"/>
</world>
