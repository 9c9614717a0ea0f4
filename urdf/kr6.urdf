<?xml version="1.0"?>
<!-- KUKA KR 6(-2) (2005-era KR 6 of the UFRJ chapter), kuka_kdl model.
     Same arm as the KR 16-2; c4 = 0.115 m and the A4..A6 speeds are INFERRED from ARTE KR6_2 only.
     Joint values are the KUKA axis angles A1..A6 in radians (no offset, no sign change).
     Sources and assumptions of every number: urdf/README.md. -->
<robot name="kr6">
  <material name="kuka_orange"><color rgba="0.96 0.47 0.0 1.0"/></material>
  <material name="kuka_black"><color rgba="0.05 0.05 0.05 1.0"/></material>

  <!-- base_link: robot mounting frame, massless root (KDL ignores a root link inertia);
       base: KUKA $ROBROOT frame (REP-199), carries the base housing -->
  <link name="base_link"/>
  <link name="base">
    <!-- generated from urdf/solids by kuka-kdl inertia (write mode): edit the solid model, not this -->
    <inertial>
      <origin xyz="-0.0240936462 0 0.073359285" rpy="0 0 0"/>
      <mass value="40"/>
      <inertia ixx="0.789195193" ixy="0" ixz="0.035312337" iyy="0.997274045" iyz="0" izz="1.49401517"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.5 0.5 0.05"/></geometry>
      <material name="kuka_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.2" length="0.15"/></geometry>
      <material name="kuka_black"/>
    </visual>
    <visual>
      <origin xyz="-0.25 0 0.11" rpy="0 0 0"/>
      <geometry><box size="0.1 0.2 0.12"/></geometry>
      <material name="kuka_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.5 0.5 0.05"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.2" length="0.15"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.25 0 0.11" rpy="0 0 0"/>
      <geometry><box size="0.1 0.2 0.12"/></geometry>
    </collision>
  </link>
  <link name="link_1">
    <!-- generated from urdf/solids by kuka-kdl inertia (write mode): edit the solid model, not this -->
    <inertial>
      <origin xyz="0.034370712 0.0153953925 -0.273466224" rpy="0 0 0"/>
      <mass value="69"/>
      <inertia ixx="3.46718181" ixy="-0.478355203" ixz="-1.23814828" iyy="4.33111282" iyz="-0.414022146" izz="3.51826604"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.43" rpy="0 0 0"/>
      <geometry><cylinder radius="0.2" length="0.09"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="-0.05 0 -0.275" rpy="0 0 0"/>
      <geometry><box size="0.4 0.4 0.22"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.26 0.165 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.14" length="0.07"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.26 -0.165 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.14" length="0.07"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.19 0.165 -0.095" rpy="0 0 0"/>
      <geometry><box size="0.28 0.03 0.19"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.19 -0.165 -0.095" rpy="0 0 0"/>
      <geometry><box size="0.28 0.03 0.19"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.26 0.28 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.06" length="0.16"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="-0.31 -0.1 -0.295" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.18"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.43" rpy="0 0 0"/>
      <geometry><cylinder radius="0.2" length="0.09"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.05 0 -0.275" rpy="0 0 0"/>
      <geometry><box size="0.4 0.4 0.22"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.26 0.165 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.14" length="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.26 -0.165 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.14" length="0.07"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.19 0.165 -0.095" rpy="0 0 0"/>
      <geometry><box size="0.28 0.03 0.19"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.19 -0.165 -0.095" rpy="0 0 0"/>
      <geometry><box size="0.28 0.03 0.19"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.26 0.28 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.06" length="0.16"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.31 -0.1 -0.295" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.18"/></geometry>
    </collision>
  </link>
  <link name="link_2">
    <!-- generated from urdf/solids by kuka-kdl inertia (write mode): edit the solid model, not this -->
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="38.767"/>
      <inertia ixx="0.917535441" ixy="0.716572015" ixz="0.14623075" iyy="8.98832832" iyz="-0.0029376565" izz="8.95357212"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.13" length="0.26"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.23 0 0" rpy="0 0 0"/>
      <geometry><box size="0.22 0.22 0.2"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.57 0.135 0" rpy="0 0 0"/>
      <geometry><box size="0.48 0.05 0.2"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.57 -0.135 0" rpy="0 0 0"/>
      <geometry><box size="0.48 0.05 0.2"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.68 0.23 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.055" length="0.14"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.13" length="0.26"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.23 0 0" rpy="0 0 0"/>
      <geometry><box size="0.22 0.22 0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.57 0.135 0" rpy="0 0 0"/>
      <geometry><box size="0.48 0.05 0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.57 -0.135 0" rpy="0 0 0"/>
      <geometry><box size="0.48 0.05 0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.68 0.23 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.055" length="0.14"/></geometry>
    </collision>
  </link>
  <link name="link_3">
    <!-- generated from urdf/solids by kuka-kdl inertia (write mode): edit the solid model, not this -->
    <inertial>
      <origin xyz="-0.0496732172 0 -0.0224797222" rpy="0 0 0"/>
      <mass value="36.5"/>
      <inertia ixx="0.275521288" ixy="0" ixz="-0.00150720467" iyy="0.692595972" iyz="0" izz="0.669108455"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.02" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.13" length="0.21"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="-0.145 0 -0.035" rpy="0 0 0"/>
      <geometry><box size="0.03 0.2 0.2"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.155 0 -0.035" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.085" length="0.05"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="-0.225 0.048 0.01" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.036" length="0.13"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="-0.225 -0.048 0.01" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.036" length="0.13"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="-0.225 0 -0.09" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.036" length="0.13"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.13" length="0.21"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.145 0 -0.035" rpy="0 0 0"/>
      <geometry><box size="0.03 0.2 0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.155 0 -0.035" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.085" length="0.05"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.225 0.048 0.01" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.036" length="0.13"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.225 -0.048 0.01" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.036" length="0.13"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.225 0 -0.09" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.036" length="0.13"/></geometry>
    </collision>
  </link>
  <link name="link_4">
    <!-- generated from urdf/solids by kuka-kdl inertia (write mode): edit the solid model, not this -->
    <inertial>
      <origin xyz="-0.253117897 0 0" rpy="0 0 0"/>
      <mass value="15.5"/>
      <inertia ixx="0.0665815284" ixy="0" ixz="0" iyy="0.535075568" iyz="0" izz="0.547524186"/>
    </inertial>
    <visual>
      <origin xyz="-0.475 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.085" length="0.03"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="-0.285 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.07" length="0.35"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="-0.09 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.17 0.14"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.0725 0" rpy="0 0 0"/>
      <geometry><box size="0.14 0.025 0.12"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0 -0.0725 0" rpy="0 0 0"/>
      <geometry><box size="0.14 0.025 0.12"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="-0.475 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.085" length="0.03"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.285 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.07" length="0.35"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.09 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.17 0.14"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.0725 0" rpy="0 0 0"/>
      <geometry><box size="0.14 0.025 0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.0725 0" rpy="0 0 0"/>
      <geometry><box size="0.14 0.025 0.12"/></geometry>
    </collision>
  </link>
  <link name="link_5">
    <!-- generated from urdf/solids by kuka-kdl inertia (write mode): edit the solid model, not this -->
    <inertial>
      <origin xyz="0.00706674473 0 0" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.0100841628" ixy="0" ixz="0" iyy="0.0106988077" iyz="0" izz="0.0120477539"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.0725 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0725 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.045" length="0.035"/></geometry>
    </collision>
  </link>
  <link name="link_6">
    <!-- generated from urdf/solids by kuka-kdl inertia (write mode): edit the solid model, not this -->
    <inertial>
      <origin xyz="0.0947605634 0 0" rpy="0 0 0"/>
      <mass value="1.233"/>
      <inertia ixx="0.000983306646" ixy="0" ixz="0" iyy="0.000736584945" iyz="0" izz="0.000736584945"/>
    </inertial>
    <visual>
      <origin xyz="0.105 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.045" length="0.02"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.08 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.03" length="0.03"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0.105 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.045" length="0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.08 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.03" length="0.03"/></geometry>
    </collision>
  </link>
  <link name="flange"/>
  <link name="tool0"/>

  <joint name="base_link-base" type="fixed">
    <parent link="base_link"/>
    <child link="base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="a1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.675" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <!-- A1: -185..185 deg, 156 deg/s; effort ASSUMED (urdf/README.md) -->
    <limit lower="-3.228859116" upper="3.228859116" velocity="2.722713633" effort="1270"/>
  </joint>
  <joint name="a2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.26 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- A2: -155..35 deg, 156 deg/s; effort ASSUMED (urdf/README.md) -->
    <limit lower="-2.705260341" upper="0.6108652382" velocity="2.722713633" effort="1300"/>
  </joint>
  <joint name="a3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.68 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- A3: -130..154 deg, 156 deg/s; effort ASSUMED (urdf/README.md) -->
    <limit lower="-2.268928028" upper="2.687807048" velocity="2.722713633" effort="290"/>
  </joint>
  <joint name="a4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0.67 0 -0.035" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <!-- A4: -350..350 deg, 343 deg/s; effort ASSUMED (urdf/README.md) -->
    <limit lower="-6.108652382" upper="6.108652382" velocity="5.986479334" effort="30"/>
  </joint>
  <joint name="a5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- A5: -130..130 deg, 362 deg/s; effort ASSUMED (urdf/README.md) -->
    <limit lower="-2.268928028" upper="2.268928028" velocity="6.318091892" effort="30"/>
  </joint>
  <joint name="a6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <!-- A6: -350..350 deg, 659 deg/s; effort ASSUMED (urdf/README.md) -->
    <limit lower="-6.108652382" upper="6.108652382" velocity="11.50171977" effort="10"/>
  </joint>
  <joint name="link_6-flange" type="fixed">
    <parent link="link_6"/>
    <child link="flange"/>
    <!-- c4: wrist centre to mounting flange -->
    <origin xyz="0.115 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <parent link="flange"/>
    <child link="tool0"/>
    <!-- REP-199 tool0: z out of the flange (KUKA's flange frame has x out of it) -->
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
</robot>
