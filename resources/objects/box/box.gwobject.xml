<?xml version="1.0" encoding="UTF-8"?>
<objectDescription xmlns="http://graspwright.org/xml/1" version="1" name="box" href="box.urdf">
  <surface friction="0.5"/>
  <mass value="0.15"/>
</objectDescription>
