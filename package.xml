<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>kuka_kdl</name>
  <version>0.11.2</version>
  <description>
    The KUKA KR 16 KS and KR 6 for orocos KDL: URDF models with solid-model inertias, a urdfdom to KDL
    loader that builds what kdl_parser builds, closed-form inverse kinematics as KDL::ChainIkSolverPos
    solvers (OPW and the source papers' methods, with KUKA Status and Turn), Lagrange-Euler dynamics
    cross-checked against KDL's RNE, a URDF validator, and the welding paper's program solved, timed and
    exported as KRL, with the kuka-kdl command-line tool, a Python package (numpy) and a self-contained
    3-D view of the cell in HTML. No ROS dependency.
  </description>
  <maintainer email="kuka_kdl@example.org">kuka_kdl developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>orocos_kdl</depend>
  <depend>urdfdom</depend>
  <depend>eigen</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <build_depend>tinyxml2</build_depend>
  <depend>fcl</depend>
  <build_depend>cli11</build_depend>
  <build_depend>pybind11-dev</build_depend>
  <build_depend>python3-dev</build_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>libjs-three</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>chromium</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
