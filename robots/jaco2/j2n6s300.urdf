<?xml version="1.0"?>
<!--
  Kinova Jaco2, 6 DOF, curved 60-degree wrist, 3-finger hand (j2n6s300), written for estbench.

  Written by hand from the numbers in robots/README.md (which says where each one comes from):
  joint origins and axes as in kinova-ros j2n6s300.xacro; masses and centres of mass as in
  kinova-ros kinova_inertial.xacro; inertias from kinova-ros's uniform-cylinder formula evaluated
  with the link's own mass (kinova-ros feeds stale, lower masses to the formula for the wrists and
  the hand); joint speed limits 36 deg/s (joints 1-3) and 48 deg/s (joints 4-6); URDF efforts as in
  kinova-ros (the actuators' peak torques, which the simulation uses, are in j2n6s300_actuators.yaml).
  The fingers are rigid here (fixed joints at the open position): estbench simulates the arm, and
  the six finger links together weigh 0.06 kg.
  No meshes: estbench needs only kinematics and inertia.
-->
<robot name="j2n6s300">
  <link name="root"/>

  <joint name="j2n6s300_joint_base" type="fixed">
    <parent link="root"/>
    <child link="j2n6s300_link_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="j2n6s300_link_base">
    <inertial>
      <mass value="0.46784"/>
      <origin xyz="0 0 0.1255" rpy="0 0 0"/>
      <inertia ixx="9.5127e-4" iyy="9.5127e-4" izz="3.7427e-4" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="j2n6s300_joint_1" type="continuous">
    <parent link="j2n6s300_link_base"/>
    <child link="j2n6s300_link_1"/>
    <origin xyz="0 0 0.15675" rpy="0 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="40" velocity="0.6283185307179586"/>
  </joint>

  <link name="j2n6s300_link_1">
    <inertial>
      <mass value="0.7477"/>
      <origin xyz="0 -0.002 -0.0605" rpy="0 0 0"/>
      <inertia ixx="1.52032e-3" iyy="1.52032e-3" izz="5.9816e-4" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="j2n6s300_joint_2" type="revolute">
    <parent link="j2n6s300_link_1"/>
    <child link="j2n6s300_link_2"/>
    <origin xyz="0 0.0016 -0.11875" rpy="-1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.820304748437335" upper="5.462880558742252" effort="80" velocity="0.6283185307179586"/>
  </joint>

  <link name="j2n6s300_link_2">
    <inertial>
      <mass value="0.99"/>
      <origin xyz="0 -0.2065 -0.01" rpy="0 0 0"/>
      <inertia ixx="1.05022e-2" iyy="7.9200e-4" izz="1.05022e-2" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="j2n6s300_joint_3" type="revolute">
    <parent link="j2n6s300_link_2"/>
    <child link="j2n6s300_link_3"/>
    <origin xyz="0 -0.410 0" rpy="0 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.331612557878923" upper="5.951572749300664" effort="40" velocity="0.6283185307179586"/>
  </joint>

  <link name="j2n6s300_link_3">
    <inertial>
      <mass value="0.6763"/>
      <origin xyz="0 0.081 -0.0086" rpy="0 0 0"/>
      <inertia ixx="1.42022e-3" iyy="3.0434e-4" izz="1.42022e-3" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="j2n6s300_joint_4" type="continuous">
    <parent link="j2n6s300_link_3"/>
    <child link="j2n6s300_link_4"/>
    <origin xyz="0 0.2073 -0.0114" rpy="-1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit effort="20" velocity="0.8377580409572781"/>
  </joint>

  <link name="j2n6s300_link_4">
    <inertial>
      <mass value="0.426367"/>
      <origin xyz="0 -0.037 -0.0642" rpy="0 0 0"/>
      <inertia ixx="1.8476e-4" iyy="1.8476e-4" izz="3.4109e-4" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="j2n6s300_joint_5" type="continuous">
    <parent link="j2n6s300_link_4"/>
    <child link="j2n6s300_link_5"/>
    <origin xyz="0 -0.03703 -0.06414" rpy="1.0471975511965976 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit effort="20" velocity="0.8377580409572781"/>
  </joint>

  <link name="j2n6s300_link_5">
    <inertial>
      <mass value="0.426367"/>
      <origin xyz="0 -0.037 -0.0642" rpy="0 0 0"/>
      <inertia ixx="1.8476e-4" iyy="1.8476e-4" izz="3.4109e-4" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="j2n6s300_joint_6" type="continuous">
    <parent link="j2n6s300_link_5"/>
    <child link="j2n6s300_link_6"/>
    <origin xyz="0 -0.03703 -0.06414" rpy="1.0471975511965976 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit effort="20" velocity="0.8377580409572781"/>
  </joint>

  <link name="j2n6s300_link_6">
    <inertial>
      <mass value="0.99"/>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <inertia ixx="4.7025e-4" iyy="4.7025e-4" izz="7.9200e-4" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="j2n6s300_joint_end_effector" type="fixed">
    <parent link="j2n6s300_link_6"/>
    <child link="j2n6s300_end_effector"/>
    <origin xyz="0 0 -0.1600" rpy="3.141592653589793 0 1.5707963267948966"/>
  </joint>

  <link name="j2n6s300_end_effector"/>

  <!-- Fingers: rigid, at the open position (kinova-ros finger joints at 0). -->
  <joint name="j2n6s300_joint_finger_1" type="fixed">
    <parent link="j2n6s300_link_6"/>
    <child link="j2n6s300_link_finger_1"/>
    <origin xyz="0.00279 0.03126 -0.11467" rpy="-1.7047873384941834 0.6476144647144773 1.67317415161155"/>
  </joint>
  <link name="j2n6s300_link_finger_1">
    <inertial>
      <mass value="0.01"/>
      <origin xyz="0.022 0 0" rpy="0 0 0"/>
      <inertia ixx="7.9e-7" iyy="7.9e-7" izz="8.0e-8" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="j2n6s300_joint_finger_tip_1" type="fixed">
    <parent link="j2n6s300_link_finger_1"/>
    <child link="j2n6s300_link_finger_tip_1"/>
    <origin xyz="0.044 -0.003 0" rpy="0 0 0"/>
  </joint>
  <link name="j2n6s300_link_finger_tip_1">
    <inertial>
      <mass value="0.01"/>
      <origin xyz="0.022 0 0" rpy="0 0 0"/>
      <inertia ixx="7.9e-7" iyy="7.9e-7" izz="8.0e-8" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="j2n6s300_joint_finger_2" type="fixed">
    <parent link="j2n6s300_link_6"/>
    <child link="j2n6s300_link_finger_2"/>
    <origin xyz="0.02226 -0.02707 -0.11482" rpy="-1.570796327 0.649262481663582 -1.38614049188413"/>
  </joint>
  <link name="j2n6s300_link_finger_2">
    <inertial>
      <mass value="0.01"/>
      <origin xyz="0.022 0 0" rpy="0 0 0"/>
      <inertia ixx="7.9e-7" iyy="7.9e-7" izz="8.0e-8" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="j2n6s300_joint_finger_tip_2" type="fixed">
    <parent link="j2n6s300_link_finger_2"/>
    <child link="j2n6s300_link_finger_tip_2"/>
    <origin xyz="0.044 -0.003 0" rpy="0 0 0"/>
  </joint>
  <link name="j2n6s300_link_finger_tip_2">
    <inertial>
      <mass value="0.01"/>
      <origin xyz="0.022 0 0" rpy="0 0 0"/>
      <inertia ixx="7.9e-7" iyy="7.9e-7" izz="8.0e-8" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="j2n6s300_joint_finger_3" type="fixed">
    <parent link="j2n6s300_link_6"/>
    <child link="j2n6s300_link_finger_3"/>
    <origin xyz="-0.02226 -0.02707 -0.11482" rpy="-1.570796327 0.649262481663582 -1.75545216211587"/>
  </joint>
  <link name="j2n6s300_link_finger_3">
    <inertial>
      <mass value="0.01"/>
      <origin xyz="0.022 0 0" rpy="0 0 0"/>
      <inertia ixx="7.9e-7" iyy="7.9e-7" izz="8.0e-8" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="j2n6s300_joint_finger_tip_3" type="fixed">
    <parent link="j2n6s300_link_finger_3"/>
    <child link="j2n6s300_link_finger_tip_3"/>
    <origin xyz="0.044 -0.003 0" rpy="0 0 0"/>
  </joint>
  <link name="j2n6s300_link_finger_tip_3">
    <inertial>
      <mass value="0.01"/>
      <origin xyz="0.022 0 0" rpy="0 0 0"/>
      <inertia ixx="7.9e-7" iyy="7.9e-7" izz="8.0e-8" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
</robot>
