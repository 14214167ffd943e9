<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE database [<!ENTITY secret SYSTEM "file:///etc/passwd">]>
<database xmlns="http://graspwright.org/xml/1" version="1" hand="../../../resources/hands/trident/trident.gwhand.xml">
  <metric descriptor="extents-d2" weights="1 1 1 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4"/>
  <meta name="leak" value="&secret;"/>
</database>
