<?xml version="1.0"?>
<!-- A stand-in for ROS's media_export, which Debian 12 does not package although its
     rviz depends on it (/usr/share/rviz/package.xml: exec_depend media_export). rviz
     asks rospack at start for the packages that export Ogre media through it
     (`rospack plugins` with `attrib=ogre_media_path`); without the package
     rospack prints "[rospack] Error: no such package media_export" on every start.
     Like the real one, it is only this manifest: nothing exports media through it, so
     rviz finds none, as it would with ROS's. raptor_viz's environment hook
     (env-hooks/99.raptor_viz_media_export.sh.in) puts this folder on ROS_PACKAGE_PATH,
     only where no media_export was found when the workspace was built (CMakeLists.txt). -->
<package format="2">
  <name>media_export</name>
  <version>0.3.0</version>
  <description>
    Placeholder for packages to export their media paths (Ogre media for rviz), in place
    of ROS's media_export where the distribution does not package it.
  </description>
  <maintainer email="raptor_viz@users.noreply.github.com">raptor_viz developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
