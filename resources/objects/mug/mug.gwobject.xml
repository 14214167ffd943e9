<?xml version="1.0" encoding="UTF-8"?>
<objectDescription xmlns="http://graspwright.org/xml/1" version="1" name="mug" href="mug.urdf">
  <surface friction="0.6"/>
  <mass value="0.32"/>
</objectDescription>
