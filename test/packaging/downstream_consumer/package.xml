<?xml version="1.0"?>
<package format="3">
  <name>shelf_rearrangement_consumer</name>
  <version>0.1.0</version>
  <description>A package that uses shelf_rearrangement's library as any other package would.</description>
  <maintainer email="dev@shelf-rearrangement.invalid">shelf_rearrangement developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>shelf_rearrangement</depend>
</package>
