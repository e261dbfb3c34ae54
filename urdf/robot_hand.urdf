<?xml version="1.0"?>
<!-- The thesis' robot hand (3.1.1): the open-source 3D-printed InMoov hand on its printed
     forearm, five underactuated fingers each pulled by one tendon, and a wrist servo that rolls
     the hand about the forearm axis from -45 to +45 deg. Read by sign_hand::actuate::RobotJoints (motor limits) and sign_hand::sim::RobotHand
     (the motor nodes' joint limits, the joint-state node, the RRI simulator) and by
     robot_state_publisher / rviz (launch/view_robot.launch).

     Kinematics: the same palm frame and chain names as urdf/human_hand.urdf (origin at the palm
     centre, +x toward the fingers, +y toward the little finger, +z out of the palm; metres), so
     sign_hand::sim::HandModel reads the fingers of both hands and the Leap simulator
     renders either. The joints a human hand moves and this one cannot (finger abduction, thumb
     opposition) are fixed joints here. Each finger has ONE actuated revolute joint
     (<finger>_mcp_flexion, thumb_cmc_flexion): its lower limit is the finger fully open
     (motor command 1), its upper limit fully closed (command 0, tendon pulled); the other
     phalanx joints follow it through <mimic> (one tendon bends the whole finger, as in the
     InMoov hand's URDFs, e.g. inmoov_description's right hand). wrist_roll's limits are the
     wrist command's 0..1.

     Sizes: the InMoov hand is printed at about life size of an adult male hand (palm about
     86 mm wide and 95 mm long, fingers 20 mm thick); the phalanx lengths below are measured
     off its published finger parts to the nearest few millimetres, giving a hand length
     (wrist crease to middle fingertip) of 0.203 m, in line with the 0.205 m the simulator
     assumed for the printed hand. Assumptions, not measurements of the thesis' print: the
     knuckle positions, the joint ranges (MCP 0-77 deg, PIP as MCP, DIP 0.75 x MCP; thumb
     0-32 deg at its base, MCP 0.8x and IP 0.9x that), and the printed thumb base angle.
     Visuals are plain cylinders and boxes. -->
<robot name="sign_hand_robot">
  <material name="printed_white"><color rgba="0.93 0.93 0.90 1"/></material>
  <material name="tendon_blue"><color rgba="0.25 0.45 0.85 1"/></material>
  <material name="cover_grey"><color rgba="0.55 0.55 0.58 1"/></material>

  <!-- forearm: the printed arm shell with the wrist servo in its wrist cover (3.1.2) -->
  <link name="forearm">
    <visual>
      <origin xyz="-0.1300 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0400" length="0.2600"/></geometry>
      <material name="cover_grey"/>
    </visual>
  </link>
  <!-- wrist roll: command 0 / 0.5 / 1 = -45 / 0 / +45 deg (config/poses.yaml); + turns the
       little-finger edge toward the palm normal (toward an observer the palm faces) -->
  <joint name="wrist_roll" type="revolute">
    <parent link="forearm"/>
    <child link="palm"/>
    <origin xyz="0.0750 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7854" upper="0.7854" effort="1.5" velocity="5.2"/>
  </joint>
  <link name="palm">
    <visual>
      <origin xyz="-0.0050 0.0000 0" rpy="0 0 0"/>
      <geometry><box size="0.0950 0.0860 0.0300"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <!-- the wrist crease: hand length is measured from here to the extended middle fingertip -->
  <link name="wrist"/>
  <joint name="wrist" type="fixed">
    <parent link="palm"/>
    <child link="wrist"/>
    <origin xyz="-0.0600 0 0" rpy="0 0 0"/>
  </joint>

  <!-- index: phalanges 45 / 26 / 24 mm; one tendon: index_mcp_flexion is actuated, PIP and
       DIP follow (x1.00, x0.75) -->
  <link name="index_metacarpal"/>
  <link name="index_knuckle"/>
  <link name="index_proximal">
    <visual>
      <origin xyz="0.0225 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0090" length="0.0450"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="index_middle">
    <visual>
      <origin xyz="0.0130 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0085" length="0.0260"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="index_distal">
    <visual>
      <origin xyz="0.0120 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0081" length="0.0240"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="index_tip"/>
  <joint name="index_carpal" type="fixed">
    <parent link="palm"/>
    <child link="index_metacarpal"/>
    <origin xyz="-0.0300 -0.0300 0.0000" rpy="0.00000 0.00000 0.00000"/>
  </joint>
  <joint name="index_mcp_abduction" type="fixed">
    <parent link="index_metacarpal"/>
    <child link="index_knuckle"/>
    <origin xyz="0.0700 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
  </joint>
  <joint name="index_mcp_flexion" type="revolute">
    <parent link="index_knuckle"/>
    <child link="index_proximal"/>
    <origin xyz="0.0000 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0000" upper="1.3500" effort="1" velocity="3"/>
  </joint>
  <joint name="index_pip" type="revolute">
    <parent link="index_proximal"/>
    <child link="index_middle"/>
    <origin xyz="0.0450 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0000" upper="1.3500" effort="1" velocity="3"/>
    <mimic joint="index_mcp_flexion" multiplier="1.00" offset="0"/>
  </joint>
  <joint name="index_dip" type="revolute">
    <parent link="index_middle"/>
    <child link="index_distal"/>
    <origin xyz="0.0260 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0000" upper="1.0125" effort="1" velocity="3"/>
    <mimic joint="index_mcp_flexion" multiplier="0.75" offset="0"/>
  </joint>
  <joint name="index_tip" type="fixed">
    <parent link="index_distal"/>
    <child link="index_tip"/>
    <origin xyz="0.0240 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
  </joint>

  <!-- middle: phalanges 48 / 30 / 25 mm; one tendon: middle_mcp_flexion is actuated, PIP and
       DIP follow (x1.00, x0.75) -->
  <link name="middle_metacarpal"/>
  <link name="middle_knuckle"/>
  <link name="middle_proximal">
    <visual>
      <origin xyz="0.0240 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0095" length="0.0480"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="middle_middle">
    <visual>
      <origin xyz="0.0150 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0090" length="0.0300"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="middle_distal">
    <visual>
      <origin xyz="0.0125 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0086" length="0.0250"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="middle_tip"/>
  <joint name="middle_carpal" type="fixed">
    <parent link="palm"/>
    <child link="middle_metacarpal"/>
    <origin xyz="-0.0300 -0.0090 0.0000" rpy="0.00000 0.00000 0.00000"/>
  </joint>
  <joint name="middle_mcp_abduction" type="fixed">
    <parent link="middle_metacarpal"/>
    <child link="middle_knuckle"/>
    <origin xyz="0.0720 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
  </joint>
  <joint name="middle_mcp_flexion" type="revolute">
    <parent link="middle_knuckle"/>
    <child link="middle_proximal"/>
    <origin xyz="0.0000 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0000" upper="1.3500" effort="1" velocity="3"/>
  </joint>
  <joint name="middle_pip" type="revolute">
    <parent link="middle_proximal"/>
    <child link="middle_middle"/>
    <origin xyz="0.0480 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0000" upper="1.3500" effort="1" velocity="3"/>
    <mimic joint="middle_mcp_flexion" multiplier="1.00" offset="0"/>
  </joint>
  <joint name="middle_dip" type="revolute">
    <parent link="middle_middle"/>
    <child link="middle_distal"/>
    <origin xyz="0.0300 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0000" upper="1.0125" effort="1" velocity="3"/>
    <mimic joint="middle_mcp_flexion" multiplier="0.75" offset="0"/>
  </joint>
  <joint name="middle_tip" type="fixed">
    <parent link="middle_distal"/>
    <child link="middle_tip"/>
    <origin xyz="0.0250 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
  </joint>

  <!-- ring: phalanges 45 / 28 / 24 mm; one tendon: ring_mcp_flexion is actuated, PIP and
       DIP follow (x1.00, x0.75) -->
  <link name="ring_metacarpal"/>
  <link name="ring_knuckle"/>
  <link name="ring_proximal">
    <visual>
      <origin xyz="0.0225 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0090" length="0.0450"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="ring_middle">
    <visual>
      <origin xyz="0.0140 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0085" length="0.0280"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="ring_distal">
    <visual>
      <origin xyz="0.0120 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0081" length="0.0240"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="ring_tip"/>
  <joint name="ring_carpal" type="fixed">
    <parent link="palm"/>
    <child link="ring_metacarpal"/>
    <origin xyz="-0.0300 0.0120 0.0000" rpy="0.00000 0.00000 0.00000"/>
  </joint>
  <joint name="ring_mcp_abduction" type="fixed">
    <parent link="ring_metacarpal"/>
    <child link="ring_knuckle"/>
    <origin xyz="0.0690 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
  </joint>
  <joint name="ring_mcp_flexion" type="revolute">
    <parent link="ring_knuckle"/>
    <child link="ring_proximal"/>
    <origin xyz="0.0000 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0000" upper="1.3500" effort="1" velocity="3"/>
  </joint>
  <joint name="ring_pip" type="revolute">
    <parent link="ring_proximal"/>
    <child link="ring_middle"/>
    <origin xyz="0.0450 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0000" upper="1.3500" effort="1" velocity="3"/>
    <mimic joint="ring_mcp_flexion" multiplier="1.00" offset="0"/>
  </joint>
  <joint name="ring_dip" type="revolute">
    <parent link="ring_middle"/>
    <child link="ring_distal"/>
    <origin xyz="0.0280 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0000" upper="1.0125" effort="1" velocity="3"/>
    <mimic joint="ring_mcp_flexion" multiplier="0.75" offset="0"/>
  </joint>
  <joint name="ring_tip" type="fixed">
    <parent link="ring_distal"/>
    <child link="ring_tip"/>
    <origin xyz="0.0240 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
  </joint>

  <!-- pinky: phalanges 36 / 22 / 21 mm; one tendon: pinky_mcp_flexion is actuated, PIP and
       DIP follow (x1.00, x0.75) -->
  <link name="pinky_metacarpal"/>
  <link name="pinky_knuckle"/>
  <link name="pinky_proximal">
    <visual>
      <origin xyz="0.0180 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0080" length="0.0360"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="pinky_middle">
    <visual>
      <origin xyz="0.0110 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0076" length="0.0220"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="pinky_distal">
    <visual>
      <origin xyz="0.0105 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0072" length="0.0210"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="pinky_tip"/>
  <joint name="pinky_carpal" type="fixed">
    <parent link="palm"/>
    <child link="pinky_metacarpal"/>
    <origin xyz="-0.0300 0.0310 0.0000" rpy="0.00000 0.00000 0.00000"/>
  </joint>
  <joint name="pinky_mcp_abduction" type="fixed">
    <parent link="pinky_metacarpal"/>
    <child link="pinky_knuckle"/>
    <origin xyz="0.0600 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
  </joint>
  <joint name="pinky_mcp_flexion" type="revolute">
    <parent link="pinky_knuckle"/>
    <child link="pinky_proximal"/>
    <origin xyz="0.0000 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0000" upper="1.3500" effort="1" velocity="3"/>
  </joint>
  <joint name="pinky_pip" type="revolute">
    <parent link="pinky_proximal"/>
    <child link="pinky_middle"/>
    <origin xyz="0.0360 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0000" upper="1.3500" effort="1" velocity="3"/>
    <mimic joint="pinky_mcp_flexion" multiplier="1.00" offset="0"/>
  </joint>
  <joint name="pinky_dip" type="revolute">
    <parent link="pinky_middle"/>
    <child link="pinky_distal"/>
    <origin xyz="0.0220 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0000" upper="1.0125" effort="1" velocity="3"/>
    <mimic joint="pinky_mcp_flexion" multiplier="0.75" offset="0"/>
  </joint>
  <joint name="pinky_tip" type="fixed">
    <parent link="pinky_distal"/>
    <child link="pinky_tip"/>
    <origin xyz="0.0210 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
  </joint>

  <!-- thumb: metacarpal 44 mm, phalanges 33 / 28 mm. Its base is printed at a fixed
       40 deg toward the radial side and 30 deg out of the palm plane (thumb_cmc_abduction is
       fixed: no opposition servo); thumb_cmc_flexion is actuated and swings it over the
       curled index and middle fingers, MCP and IP follow (x0.80, x0.90). Its tip
       cannot reach the ring or little finger (digit 6, thesis 4.1). -->
  <link name="thumb_trapezium"/>
  <link name="thumb_metacarpal">
    <visual>
      <origin xyz="0.0220 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0110" length="0.0440"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="thumb_proximal">
    <visual>
      <origin xyz="0.0165 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0100" length="0.0330"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="thumb_distal">
    <visual>
      <origin xyz="0.0140 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0095" length="0.0280"/></geometry>
      <material name="printed_white"/>
    </visual>
  </link>
  <link name="thumb_tip"/>
  <joint name="thumb_cmc_abduction" type="fixed">
    <parent link="palm"/>
    <child link="thumb_trapezium"/>
    <origin xyz="-0.0300 -0.0250 0.0120" rpy="0.00000 -0.52360 -0.69813"/>
  </joint>
  <joint name="thumb_cmc_flexion" type="revolute">
    <parent link="thumb_trapezium"/>
    <child link="thumb_metacarpal"/>
    <origin xyz="0.0000 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0000" upper="0.5500" effort="1" velocity="3"/>
  </joint>
  <joint name="thumb_mcp" type="revolute">
    <parent link="thumb_metacarpal"/>
    <child link="thumb_proximal"/>
    <origin xyz="0.0440 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -0.70711 0.70711"/>
    <limit lower="0.0000" upper="0.4400" effort="1" velocity="3"/>
    <mimic joint="thumb_cmc_flexion" multiplier="0.80" offset="0"/>
  </joint>
  <joint name="thumb_ip" type="revolute">
    <parent link="thumb_proximal"/>
    <child link="thumb_distal"/>
    <origin xyz="0.0330 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
    <axis xyz="0 -0.70711 0.70711"/>
    <limit lower="0.0000" upper="0.4950" effort="1" velocity="3"/>
    <mimic joint="thumb_cmc_flexion" multiplier="0.90" offset="0"/>
  </joint>
  <joint name="thumb_tip" type="fixed">
    <parent link="thumb_distal"/>
    <child link="thumb_tip"/>
    <origin xyz="0.0280 0.0000 0.0000" rpy="0.00000 0.00000 0.00000"/>
  </joint>
</robot>
