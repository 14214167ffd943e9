<?xml version="1.0" encoding="UTF-8"?>
<!-- A database that does not say which hand it is for: it must not open. -->
<database xmlns="http://graspwright.org/xml/1" version="1">
  <leaf/>
</database>
