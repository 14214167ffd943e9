<?xml version="1.0" encoding="UTF-8"?>
<objectDescription xmlns="http://graspwright.org/xml/1" version="1" name="pen" href="pen.urdf">
  <surface friction="0.4"/>
  <mass value="0.015"/>
</objectDescription>
