<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE database [
 <!ENTITY a "lollollollollollollollollollol">
 <!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">
 <!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">
 <!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;">
 <!ENTITY e "&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;">
 <!ENTITY f "&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;">
 <!ENTITY g "&f;&f;&f;&f;&f;&f;&f;&f;&f;&f;">
 <!ENTITY h "&g;&g;&g;&g;&g;&g;&g;&g;&g;&g;">
 <!ENTITY i "&h;&h;&h;&h;&h;&h;&h;&h;&h;&h;">
]>
<database xmlns="http://graspwright.org/xml/1" version="1" hand="../../../resources/hands/trident/trident.gwhand.xml">
  <metric descriptor="extents-d2" weights="1 1 1 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4"/>
  <meta name="laughs" value="&i;"/>
</database>
