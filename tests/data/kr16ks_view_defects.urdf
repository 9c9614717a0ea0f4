<?xml version="1.0"?>
<!-- A COPY of urdf/kr16ks.urdf with two deliberate defects, for kuka-kdl view with validate (tests/view,
     the screenshot in docs/images): link_3's centre of mass moved 0.6 m out of its collision shapes
     (inertia.com_outside_collision) and link_5's ixx larger than iyy + izz (inertia.triangle).
     KUKA KR 16 KS (shelf-mounted KR 16 arm), kuka_kdl model.
     The arm is the KR 16(-2) arm; the shelf base column (c1, a1) is ASSUMED equal to the floor KR 16.
     Joint values are the KUKA axis angles A1..A6 in radians (no offset, no sign change).
     Sources and assumptions of every number: urdf/README.md. -->
<robot name="kr16ks">
  <material name="kuka_orange"><color rgba="0.96 0.47 0.0 1.0"/></material>
  <material name="kuka_black"><color rgba="0.05 0.05 0.05 1.0"/></material>

  <!-- base_link: robot mounting frame, massless root (KDL ignores a root link inertia);
       base: KUKA $ROBROOT frame (REP-199), carries the base housing -->
  <link name="base_link"/>
  <link name="base">
    <!-- generated from urdf/solids by kuka-kdl inertia (write mode): edit the solid model, not this -->
    <inertial>
      <origin xyz="-0.0240936462 0 0.073359285" rpy="0 0 0"/>
      <mass value="42"/>
      <inertia ixx="0.828654953" ixy="0" ixz="0.0370779539" iyy="1.04713775" iyz="0" izz="1.56871593"/>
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
      <origin xyz="0.0356839932 0.0208129289 -0.247761689" rpy="0 0 0"/>
      <mass value="78"/>
      <inertia ixx="4.14623474" ixy="-0.750887946" ixz="-1.54799329" iyy="5.32649564" iyz="-0.593902702" izz="4.57061814"/>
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
      <origin xyz="0.26 0.29 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.065" length="0.18"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="-0.315 -0.1 -0.285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2"/></geometry>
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
      <origin xyz="0.26 0.29 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.065" length="0.18"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.315 -0.1 -0.285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="link_2">
    <!-- generated from urdf/solids by kuka-kdl inertia (write mode): edit the solid model, not this -->
    <inertial>
      <origin xyz="0.358418732 0.045567131 0" rpy="0 0 0"/>
      <mass value="40"/>
      <inertia ixx="0.798464889" ixy="-0.541038451" ixz="0" iyy="3.48160209" iyz="0" izz="3.97174283"/>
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
      <origin xyz="0.68 0.235 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.06" length="0.15"/></geometry>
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
      <origin xyz="0.68 0.235 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.06" length="0.15"/></geometry>
    </collision>
  </link>
  <link name="link_3">
    <!-- generated from urdf/solids by kuka-kdl inertia (write mode): edit the solid model, not this -->
    <inertial>
      <origin xyz="-0.0580964445 0.6 -0.0220664696" rpy="0 0 0"/>
      <mass value="43.5"/>
      <inertia ixx="0.321659876" ixy="0" ixz="-0.00316726142" iyy="0.85971377" iyz="0" izz="0.832310051"/>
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
      <origin xyz="-0.235 0.048 0.01" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.042" length="0.15"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="-0.235 -0.048 0.01" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.042" length="0.15"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="-0.235 0 -0.09" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.042" length="0.15"/></geometry>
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
      <origin xyz="-0.235 0.048 0.01" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.042" length="0.15"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.235 -0.048 0.01" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.042" length="0.15"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.235 0 -0.09" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.042" length="0.15"/></geometry>
    </collision>
  </link>
  <link name="link_4">
    <!-- generated from urdf/solids by kuka-kdl inertia (write mode): edit the solid model, not this -->
    <inertial>
      <origin xyz="-0.253117897 0 0" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="0.0859116496" ixy="0" ixz="0" iyy="0.690420087" iyz="0" izz="0.706482821"/>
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
      <origin xyz="0.0221867138 0 0" rpy="0 0 0"/>
      <mass value="9.5"/>
      <inertia ixx="0.0982954808" ixy="0" ixz="0" iyy="0.0290832752" iyz="0" izz="0.0312049364"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.0925 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.05" length="0.075"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0925 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.05" length="0.075"/></geometry>
    </collision>
  </link>
  <link name="link_6">
    <!-- generated from urdf/solids by kuka-kdl inertia (write mode): edit the solid model, not this -->
    <inertial>
      <origin xyz="0.132942639 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0018853131" ixy="0" ixz="0" iyy="0.00155488069" iyz="0" izz="0.00155488069"/>
    </inertial>
    <visual>
      <origin xyz="0.148 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.05" length="0.02"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0.118 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0.148 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.05" length="0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.118 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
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
    <limit lower="-3.228859116" upper="3.228859116" velocity="2.722713633" effort="2010"/>
  </joint>
  <joint name="a2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.26 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- A2: -155..35 deg, 156 deg/s; effort ASSUMED (urdf/README.md) -->
    <limit lower="-2.705260341" upper="0.6108652382" velocity="2.722713633" effort="2070"/>
  </joint>
  <joint name="a3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.68 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- A3: -130..154 deg, 156 deg/s; effort ASSUMED (urdf/README.md) -->
    <limit lower="-2.268928028" upper="2.687807048" velocity="2.722713633" effort="570"/>
  </joint>
  <joint name="a4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0.67 0 -0.035" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <!-- A4: -350..350 deg, 330 deg/s; effort ASSUMED (urdf/README.md) -->
    <limit lower="-6.108652382" upper="6.108652382" velocity="5.759586532" effort="100"/>
  </joint>
  <joint name="a5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- A5: -130..130 deg, 330 deg/s; effort ASSUMED (urdf/README.md) -->
    <limit lower="-2.268928028" upper="2.268928028" velocity="5.759586532" effort="100"/>
  </joint>
  <joint name="a6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <!-- A6: -350..350 deg, 615 deg/s; effort ASSUMED (urdf/README.md) -->
    <limit lower="-6.108652382" upper="6.108652382" velocity="10.7337749" effort="10"/>
  </joint>
  <joint name="link_6-flange" type="fixed">
    <parent link="link_6"/>
    <child link="flange"/>
    <!-- c4: wrist centre to mounting flange -->
    <origin xyz="0.158 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <parent link="flange"/>
    <child link="tool0"/>
    <!-- REP-199 tool0: z out of the flange (KUKA's flange frame has x out of it) -->
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
</robot>
