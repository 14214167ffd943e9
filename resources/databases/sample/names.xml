<?xml version="1.0" encoding="UTF-8"?>
<nameFilters xmlns="http://graspwright.org/xml/1" version="1" entries="10"/>
