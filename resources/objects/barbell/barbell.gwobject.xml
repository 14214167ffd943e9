<?xml version="1.0" encoding="UTF-8"?>
<objectDescription xmlns="http://graspwright.org/xml/1" version="1" name="barbell" href="barbell.urdf">
  <surface friction="0.7"/>
</objectDescription>
