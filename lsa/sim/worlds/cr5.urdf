<?xml version="1.0"?>
<!-- Dobot CR5 for the lsa kit, written from the published joint chain, masses and
     mesh bounding boxes (see lsa/worlds/cr5.py); primitive shapes, no official meshes.
     Joint velocity pi rad/s and efforts are the kit's choice: the official files give none.
     tool_point sits 0.05 m beyond the flange along its z axis. -->
<robot name="cr5">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.035"/><mass value="0.909"/><inertia ixx="0.00162628" ixy="0" ixz="0" iyy="0.00162628" iyz="0" izz="0.00248884"/></inertial>
    <visual><origin xyz="0 0 0.0355" rpy="0 0 0"/><geometry><cylinder radius="0.074" length="0.071"/></geometry><material name="c773"><color rgba="0.25 0.27 0.30 1"/></material></visual>
    <collision><origin xyz="0 0 0.0355" rpy="0 0 0"/><geometry><cylinder radius="0.074" length="0.071"/></geometry></collision>
  </link>
  <link name="Link1">
    <inertial><origin xyz="0 0 -0.03"/><mass value="1.612"/><inertia ixx="0.00415718" ixy="0" ixz="0" iyy="0.00415718" iyz="0" izz="0.00304849"/></inertial>
    <visual><origin xyz="0 0 -0.038" rpy="0 0 0"/><geometry><cylinder radius="0.0615" length="0.076"/></geometry><material name="c209"><color rgba="0.80 0.82 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 -0.038" rpy="0 0 0"/><geometry><cylinder radius="0.0615" length="0.076"/></geometry></collision>
    <visual><origin xyz="0 0 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.0615" length="0.13"/></geometry><material name="c78"><color rgba="0.16 0.45 0.75 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.0615" length="0.13"/></geometry></collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/><child link="Link1"/>
    <origin xyz="0 0 0.147" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="300" velocity="3.14159"/>
  </joint>
  <link name="Link2">
    <inertial><origin xyz="-0.2135 0 0.147"/><mass value="5.519"/><inertia ixx="0.0163988" ixy="0" ixz="0" iyy="0.151293" iyz="0" izz="0.142345"/></inertial>
    <visual><origin xyz="-0.2135 0 0.147" rpy="0 0 0"/><geometry><box size="0.427 0.085 0.085"/></geometry><material name="c209"><color rgba="0.80 0.82 0.85 1"/></material></visual>
    <collision><origin xyz="-0.2135 0 0.147" rpy="0 0 0"/><geometry><box size="0.427 0.085 0.085"/></geometry></collision>
    <visual><origin xyz="0 0 0.147" rpy="0 0 0"/><geometry><cylinder radius="0.0615" length="0.166"/></geometry><material name="c78"><color rgba="0.16 0.45 0.75 1"/></material></visual>
    <collision><origin xyz="0 0 0.147" rpy="0 0 0"/><geometry><cylinder radius="0.0615" length="0.166"/></geometry></collision>
    <visual><origin xyz="-0.427 0 0.147" rpy="0 0 0"/><geometry><cylinder radius="0.0615" length="0.166"/></geometry><material name="c78"><color rgba="0.16 0.45 0.75 1"/></material></visual>
    <collision><origin xyz="-0.427 0 0.147" rpy="0 0 0"/><geometry><cylinder radius="0.0615" length="0.166"/></geometry></collision>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="Link1"/><child link="Link2"/>
    <origin xyz="0 0 0" rpy="1.5708 1.5708 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="300" velocity="3.14159"/>
  </joint>
  <link name="Link3">
    <inertial><origin xyz="-0.1785 0 0.022"/><mass value="2.854"/><inertia ixx="0.00637488" ixy="0" ixz="0" iyy="0.055535" iyz="0" izz="0.0514909"/></inertial>
    <visual><origin xyz="-0.1785 0 0.022" rpy="0 0 0"/><geometry><box size="0.357 0.07 0.07"/></geometry><material name="c209"><color rgba="0.80 0.82 0.85 1"/></material></visual>
    <collision><origin xyz="-0.1785 0 0.022" rpy="0 0 0"/><geometry><box size="0.357 0.07 0.07"/></geometry></collision>
    <visual><origin xyz="0 0 0.022" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.148"/></geometry><material name="c78"><color rgba="0.16 0.45 0.75 1"/></material></visual>
    <collision><origin xyz="0 0 0.022" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.148"/></geometry></collision>
    <visual><origin xyz="-0.357 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.042" length="0.1"/></geometry><material name="c78"><color rgba="0.16 0.45 0.75 1"/></material></visual>
    <collision><origin xyz="-0.357 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.042" length="0.1"/></geometry></collision>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="Link2"/><child link="Link3"/>
    <origin xyz="-0.427 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.86" upper="2.86" effort="150" velocity="3.14159"/>
  </joint>
  <link name="Link4">
    <inertial><origin xyz="0 0 0"/><mass value="0.671"/><inertia ixx="0.00110111" ixy="0" ixz="0" iyy="0.00110111" iyz="0" izz="0.000591822"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.042" length="0.12"/></geometry><material name="c209"><color rgba="0.80 0.82 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.042" length="0.12"/></geometry></collision>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="Link3"/><child link="Link4"/>
    <origin xyz="-0.357 0 0.141" rpy="0 0 -1.5708"/><axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="100" velocity="3.14159"/>
  </joint>
  <link name="Link5">
    <inertial><origin xyz="0 0 0"/><mass value="0.727"/><inertia ixx="0.00119301" ixy="0" ixz="0" iyy="0.00119301" iyz="0" izz="0.000641214"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.042" length="0.12"/></geometry><material name="c78"><color rgba="0.16 0.45 0.75 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.042" length="0.12"/></geometry></collision>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="Link4"/><child link="Link5"/>
    <origin xyz="0 -0.116 0" rpy="1.5708 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="100" velocity="3.14159"/>
  </joint>
  <link name="Link6">
    <inertial><origin xyz="0 0 -0.019"/><mass value="0.158"/><inertia ixx="8.54122e-05" ixy="0" ixz="0" iyy="8.54122e-05" iyz="0" izz="0.000132799"/></inertial>
    <visual><origin xyz="0 0 -0.019" rpy="0 0 0"/><geometry><cylinder radius="0.041" length="0.038"/></geometry><material name="c773"><color rgba="0.25 0.27 0.30 1"/></material></visual>
    <collision><origin xyz="0 0 -0.019" rpy="0 0 0"/><geometry><cylinder radius="0.041" length="0.038"/></geometry></collision>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="Link5"/><child link="Link6"/>
    <origin xyz="0 0.105 0" rpy="-1.5708 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="6.28" effort="100" velocity="3.14159"/>
  </joint>
  <link name="tool_point">
    <inertial><origin xyz="0 0 -0.025"/><mass value="0.02"/><inertia ixx="4.48667e-06" ixy="0" ixz="0" iyy="4.48667e-06" iyz="0" izz="6.4e-07"/></inertial>
    <visual><origin xyz="0 0 -0.025" rpy="0 0 0"/><geometry><cylinder radius="0.008" length="0.05"/></geometry><material name="c199"><color rgba="0.95 0.55 0.15 1"/></material></visual>
    <collision><origin xyz="0 0 -0.025" rpy="0 0 0"/><geometry><cylinder radius="0.008" length="0.05"/></geometry></collision>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="Link6"/><child link="tool_point"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
</robot>
