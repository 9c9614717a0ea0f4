<?xml version="1.0"?>
<!-- link2's collision mesh is in no package folder: it cannot be read (collision.mesh_unreadable, an error) -->
<robot name="broken">
  <link name="base_link"></link>
  <link name="link1"><inertial><origin xyz="0 0 0.1"/><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial><collision><origin xyz="0 0 0.1"/><geometry><box size="0.2 0.2 0.3"/></geometry></collision></link>
  <link name="link2"><inertial><origin xyz="0 0 0.1"/><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial><collision><geometry><mesh filename="package://nowhere/link2.stl"/></geometry></collision></link>
  <link name="tool0"/>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="link1"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="2" effort="50"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0.4"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="2" effort="50"/></joint>
  <joint name="j3" type="fixed"><parent link="link2"/><child link="tool0"/><origin xyz="0 0 0.2"/></joint>
</robot>
