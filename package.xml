<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>kuka_kdl</name>
  <version>0.2.0</version>
  <description>
    URDF models of the KUKA KR 16 KS and KR 6 arms with CAD-derived inertias, a urdfdom to KDL loader
    identical to kdl_parser, KUKA conventions (XYZABC), and the kuka-kdl command-line tool
    (forward kinematics, URDF validation, inertia generation). No ROS dependency.
  </description>
  <maintainer email="kuka_kdl@example.org">kuka_kdl developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>orocos_kdl</depend>
  <depend>urdfdom</depend>
  <depend>eigen</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <build_depend>tinyxml2</build_depend>
  <build_depend>cli11</build_depend>

  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
