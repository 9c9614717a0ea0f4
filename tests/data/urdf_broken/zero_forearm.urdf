<?xml version="1.0"?>
<!-- a KR-like 6R arm with the wrist centre on axis 3 (c3 = a2 = 0): A3 is not fixed by the wrist centre (the OPW closed form refuses it: forearm_length) -->
<robot name="zero_forearm">
  <link name="base_link"/>
  <link name="link_1"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="link_2"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="link_3"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="link_4"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="link_5"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="link_6"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="tool0"/>
  <joint name="a1" type="revolute"><parent link="base_link"/><child link="link_1"/><origin xyz="0 0 0.4"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="50"/></joint>
  <joint name="a2" type="revolute"><parent link="link_1"/><child link="link_2"/><origin xyz="0.025 0 0.275"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="2" effort="50"/></joint>
  <joint name="a3" type="revolute"><parent link="link_2"/><child link="link_3"/><origin xyz="0.56 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="2" effort="50"/></joint>
  <joint name="a4" type="revolute"><parent link="link_3"/><child link="link_4"/><origin xyz="0 0 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" velocity="2" effort="50"/></joint>
  <joint name="a5" type="revolute"><parent link="link_4"/><child link="link_5"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="2" effort="50"/></joint>
  <joint name="a6" type="revolute"><parent link="link_5"/><child link="link_6"/><origin xyz="0 0 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" velocity="2" effort="50"/></joint>
  <joint name="tool0_joint" type="fixed"><parent link="link_6"/><child link="tool0"/><origin xyz="0.08 0 0"/></joint>
</robot>
