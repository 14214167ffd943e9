<?xml version="1.0" encoding="UTF-8"?>
<objectDescription xmlns="http://graspwright.org/xml/1" version="1" name="golf_ball" href="golf_ball.urdf">
  <surface friction="0.6"/>
  <mass value="0.0459"/>
</objectDescription>
