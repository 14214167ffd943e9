<?xml version="1.0" encoding="UTF-8"?>
<database xmlns="http://graspwright.org/xml/1" version="1" hand="../../../resources/hands/trident/trident.gwhand.xml">
  <metric descriptor="extents-d2" weights="1 1 1 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4"/>
  <leaf centre="1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0" radius="0" entries="1">
    <object name="ball" descriptor="1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0" href="../../../resources/objects/golf_ball/golf_ball.gwobject.xml">
      <grasp type="fingertip"><wrist xyz="0 0 0.1"/>
