<?xml version="1.0"?>
<!-- A parallel-jaw gripper written for reachgrasp (the project's own licence): a palm
     and two mirrored jaws on prismatic joints, the right jaw a <mimic> of the left (one
     motor opens both). Each jaw carries a rubber pad: a sphere 5 mm proud of its inner
     face near the end. Metres. -->
<robot name="parallel_gripper">
  <link name="palm">
    <collision>
      <origin xyz="0 0 -0.015"/>
      <geometry><box size="0.04 0.14 0.03"/></geometry>
    </collision>
  </link>
  <!-- Left jaw: +y of the palm, its inner face (y = 0 of its frame) toward -y. -->
  <joint name="left_jaw_joint" type="prismatic">
    <parent link="palm"/>
    <child link="left_jaw"/>
    <origin xyz="0 0.01 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.05" effort="70" velocity="0.1"/>
  </joint>
  <link name="left_jaw">
    <collision>
      <origin xyz="0 0.006 0.03"/>
      <geometry><box size="0.02 0.012 0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.005 0.05"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <!-- Right jaw: the left one mirrored in the palm's x-z plane. -->
  <joint name="right_jaw_joint" type="prismatic">
    <parent link="palm"/>
    <child link="right_jaw"/>
    <origin xyz="0 -0.01 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.05" effort="70" velocity="0.1"/>
    <mimic joint="left_jaw_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="right_jaw">
    <collision>
      <origin xyz="0 -0.006 0.03"/>
      <geometry><box size="0.02 0.012 0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.005 0.05"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
</robot>
