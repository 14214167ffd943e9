<?xml version="1.0"?>
<world xmlns="http://graspwright.org/xml/1" version="1">
  <robot/>
</world>
