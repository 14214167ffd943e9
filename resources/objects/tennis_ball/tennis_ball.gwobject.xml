<?xml version="1.0" encoding="UTF-8"?>
<!-- Felt over a pressurised rubber core: soft, about 20 kN/m under a fingertip. -->
<objectDescription xmlns="http://graspwright.org/xml/1" version="1" name="tennis_ball" href="tennis_ball.urdf">
  <surface friction="0.9" softness="soft" stiffness="20000"/>
  <mass value="0.058"/>
</objectDescription>
