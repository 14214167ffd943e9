<?xml version="1.0" encoding="UTF-8"?>
<!-- Graspwright's documents for the desktop's file manager (shared-mime-info): each by its name and,
     for a database folder's index.xml, by its root element in Graspwright's namespace. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-graspwright-world+xml">
    <comment>Graspwright world</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.gwworld.xml" weight="60"/>
    <root-XML namespaceURI="http://graspwright.org/xml/1" localName="world"/>
    <icon name="graspwright"/>
  </mime-type>
  <mime-type type="application/x-graspwright-grasp+xml">
    <comment>Graspwright grasp</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.gwgrasp.xml" weight="60"/>
    <root-XML namespaceURI="http://graspwright.org/xml/1" localName="grasp"/>
    <icon name="graspwright"/>
  </mime-type>
  <mime-type type="application/x-graspwright-database+xml">
    <comment>Graspwright grasp database</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="*.gwdb.xml" weight="60"/>
    <root-XML namespaceURI="http://graspwright.org/xml/1" localName="database"/>
    <icon name="graspwright"/>
  </mime-type>
</mime-info>
