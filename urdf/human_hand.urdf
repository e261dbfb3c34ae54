<?xml version="1.0"?>
<!-- A human right hand for the sign_hand simulator (sign_hand::sim::HandModel).

     Palm frame ("palm" link): origin at the palm centre (where the Leap SDK reports
     palm_position), +x toward the fingers (hand direction), +y toward the little finger (ulnar),
     +z out of the palm (palm normal). Right-handed for a right hand; the simulator mirrors y
     for a left hand.

     Each long finger: palm -(fixed)-> <f>_metacarpal -(<f>_mcp_abduction)-> <f>_knuckle
     -(<f>_mcp_flexion)-> <f>_proximal -(<f>_pip)-> <f>_middle -(<f>_dip)-> <f>_distal
     -(fixed)-> <f>_tip. The carpal joint sits at the metacarpal base, rotated so the metacarpal
     runs from base to knuckle; the abduction joint undoes that rotation, so zero abduction means
     "parallel to the hand direction". Flexion axes are -y: a positive angle curls toward the
     palm. Abduction axes are -z: a positive angle moves the finger toward the thumb.

     The thumb: palm -(thumb_cmc_abduction)-> thumb_trapezium -(thumb_cmc_flexion)->
     thumb_metacarpal -(thumb_mcp)-> thumb_proximal -(thumb_ip)-> thumb_distal -(fixed)->
     thumb_tip. CMC abduction lifts the thumb out of the palm plane (palmar abduction), CMC
     flexion swings it across the palm (opposition); MCP and IP curl it toward the palm and the
     fingers. The Leap SDK's zero-length thumb metacarpal has no link here: the simulator
     reports the CMC position twice (joints 0 and 1).

     Lengths: typical adult bone lengths (metacarpals and phalanges after Buryanov & Kotiuk
     2010 and Alexander & Viktor 2010), distal phalanges including the fingertip pad, giving a
     hand length (wrist crease to middle fingertip) of about 0.186 m. The simulator scales them
     per subject. -->
<robot name="human_hand_right">
  <link name="palm"/>
  <!-- the wrist crease: hand length is measured from here to the extended middle fingertip -->
  <link name="wrist"/>
  <joint name="wrist" type="fixed">
    <parent link="palm"/>
    <child link="wrist"/>
    <origin xyz="-0.0580 0 0" rpy="0 0 0"/>
  </joint>

  <!-- index: metacarpal 65.8 mm, phalanges 40.0 / 23.0 / 19.0 mm -->
  <link name="index_metacarpal"/>
  <link name="index_knuckle"/>
  <link name="index_proximal"/>
  <link name="index_middle"/>
  <link name="index_distal"/>
  <link name="index_tip"/>
  <joint name="index_carpal" type="fixed">
    <parent link="palm"/>
    <child link="index_metacarpal"/>
    <origin xyz="-0.0286 -0.0140 0" rpy="0 0 -0.19114"/>
  </joint>
  <joint name="index_mcp_abduction" type="revolute">
    <parent link="index_metacarpal"/>
    <child link="index_knuckle"/>
    <origin xyz="0.0658 0 0" rpy="0 0 0.19114"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.45" upper="0.45" effort="1" velocity="10"/>
  </joint>
  <joint name="index_mcp_flexion" type="revolute">
    <parent link="index_knuckle"/>
    <child link="index_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.35" upper="1.60" effort="1" velocity="10"/>
  </joint>
  <joint name="index_pip" type="revolute">
    <parent link="index_proximal"/>
    <child link="index_middle"/>
    <origin xyz="0.0400 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.00" upper="1.90" effort="1" velocity="10"/>
  </joint>
  <joint name="index_dip" type="revolute">
    <parent link="index_middle"/>
    <child link="index_distal"/>
    <origin xyz="0.0230 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.10" upper="1.40" effort="1" velocity="10"/>
  </joint>
  <joint name="index_tip" type="fixed">
    <parent link="index_distal"/>
    <child link="index_tip"/>
    <origin xyz="0.0190 0 0" rpy="0 0 0"/>
  </joint>

  <!-- middle: metacarpal 64.7 mm, phalanges 45.0 / 27.0 / 20.0 mm -->
  <link name="middle_metacarpal"/>
  <link name="middle_knuckle"/>
  <link name="middle_proximal"/>
  <link name="middle_middle"/>
  <link name="middle_distal"/>
  <link name="middle_tip"/>
  <joint name="middle_carpal" type="fixed">
    <parent link="palm"/>
    <child link="middle_metacarpal"/>
    <origin xyz="-0.0286 -0.0030 0" rpy="0 0 -0.04641"/>
  </joint>
  <joint name="middle_mcp_abduction" type="revolute">
    <parent link="middle_metacarpal"/>
    <child link="middle_knuckle"/>
    <origin xyz="0.0647 0 0" rpy="0 0 0.04641"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.45" upper="0.45" effort="1" velocity="10"/>
  </joint>
  <joint name="middle_mcp_flexion" type="revolute">
    <parent link="middle_knuckle"/>
    <child link="middle_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.35" upper="1.60" effort="1" velocity="10"/>
  </joint>
  <joint name="middle_pip" type="revolute">
    <parent link="middle_proximal"/>
    <child link="middle_middle"/>
    <origin xyz="0.0450 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.00" upper="1.90" effort="1" velocity="10"/>
  </joint>
  <joint name="middle_dip" type="revolute">
    <parent link="middle_middle"/>
    <child link="middle_distal"/>
    <origin xyz="0.0270 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.10" upper="1.40" effort="1" velocity="10"/>
  </joint>
  <joint name="middle_tip" type="fixed">
    <parent link="middle_distal"/>
    <child link="middle_tip"/>
    <origin xyz="0.0200 0 0" rpy="0 0 0"/>
  </joint>

  <!-- ring: metacarpal 57.8 mm, phalanges 42.0 / 26.0 / 19.5 mm -->
  <link name="ring_metacarpal"/>
  <link name="ring_knuckle"/>
  <link name="ring_proximal"/>
  <link name="ring_middle"/>
  <link name="ring_distal"/>
  <link name="ring_tip"/>
  <joint name="ring_carpal" type="fixed">
    <parent link="palm"/>
    <child link="ring_metacarpal"/>
    <origin xyz="-0.0270 0.0080 0.0020" rpy="0 0 0.09536"/>
  </joint>
  <joint name="ring_mcp_abduction" type="revolute">
    <parent link="ring_metacarpal"/>
    <child link="ring_knuckle"/>
    <origin xyz="0.0578 0 0" rpy="0 0 -0.09536"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.45" upper="0.45" effort="1" velocity="10"/>
  </joint>
  <joint name="ring_mcp_flexion" type="revolute">
    <parent link="ring_knuckle"/>
    <child link="ring_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.35" upper="1.60" effort="1" velocity="10"/>
  </joint>
  <joint name="ring_pip" type="revolute">
    <parent link="ring_proximal"/>
    <child link="ring_middle"/>
    <origin xyz="0.0420 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.00" upper="1.90" effort="1" velocity="10"/>
  </joint>
  <joint name="ring_dip" type="revolute">
    <parent link="ring_middle"/>
    <child link="ring_distal"/>
    <origin xyz="0.0260 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.10" upper="1.40" effort="1" velocity="10"/>
  </joint>
  <joint name="ring_tip" type="fixed">
    <parent link="ring_distal"/>
    <child link="ring_tip"/>
    <origin xyz="0.0195 0 0" rpy="0 0 0"/>
  </joint>

  <!-- pinky: metacarpal 54.2 mm, phalanges 33.0 / 19.0 / 18.0 mm -->
  <link name="pinky_metacarpal"/>
  <link name="pinky_knuckle"/>
  <link name="pinky_proximal"/>
  <link name="pinky_middle"/>
  <link name="pinky_distal"/>
  <link name="pinky_tip"/>
  <joint name="pinky_carpal" type="fixed">
    <parent link="palm"/>
    <child link="pinky_metacarpal"/>
    <origin xyz="-0.0255 0.0175 0.0040" rpy="0 -0.01845 0.25169"/>
  </joint>
  <joint name="pinky_mcp_abduction" type="revolute">
    <parent link="pinky_metacarpal"/>
    <child link="pinky_knuckle"/>
    <origin xyz="0.0542 0 0" rpy="0 0.01845 -0.25169"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.45" upper="0.45" effort="1" velocity="10"/>
  </joint>
  <joint name="pinky_mcp_flexion" type="revolute">
    <parent link="pinky_knuckle"/>
    <child link="pinky_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.35" upper="1.60" effort="1" velocity="10"/>
  </joint>
  <joint name="pinky_pip" type="revolute">
    <parent link="pinky_proximal"/>
    <child link="pinky_middle"/>
    <origin xyz="0.0330 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.00" upper="1.90" effort="1" velocity="10"/>
  </joint>
  <joint name="pinky_dip" type="revolute">
    <parent link="pinky_middle"/>
    <child link="pinky_distal"/>
    <origin xyz="0.0190 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.10" upper="1.40" effort="1" velocity="10"/>
  </joint>
  <joint name="pinky_tip" type="fixed">
    <parent link="pinky_distal"/>
    <child link="pinky_tip"/>
    <origin xyz="0.0180 0 0" rpy="0 0 0"/>
  </joint>

  <!-- thumb: metacarpal 46.0 mm, phalanges 32.0 / 26.0 mm; at rest 40 deg toward the radial
       side of the hand direction and 15 deg out of the palm plane -->
  <link name="thumb_trapezium"/>
  <link name="thumb_metacarpal"/>
  <link name="thumb_proximal"/>
  <link name="thumb_distal"/>
  <link name="thumb_tip"/>
  <joint name="thumb_cmc_abduction" type="revolute">
    <parent link="palm"/>
    <child link="thumb_trapezium"/>
    <origin xyz="-0.0300 -0.0200 0.0120" rpy="0 -0.26180 -0.69813"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.35" upper="1.20" effort="1" velocity="10"/>
  </joint>
  <joint name="thumb_cmc_flexion" type="revolute">
    <parent link="thumb_trapezium"/>
    <child link="thumb_metacarpal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.50" upper="1.10" effort="1" velocity="10"/>
  </joint>
  <joint name="thumb_mcp" type="revolute">
    <parent link="thumb_metacarpal"/>
    <child link="thumb_proximal"/>
    <origin xyz="0.0460 0 0" rpy="0 0 0"/>
    <axis xyz="0 -0.70711 0.70711"/>
    <limit lower="-0.20" upper="1.10" effort="1" velocity="10"/>
  </joint>
  <joint name="thumb_ip" type="revolute">
    <parent link="thumb_proximal"/>
    <child link="thumb_distal"/>
    <origin xyz="0.0320 0 0" rpy="0 0 0"/>
    <axis xyz="0 -0.70711 0.70711"/>
    <limit lower="-0.30" upper="1.40" effort="1" velocity="10"/>
  </joint>
  <joint name="thumb_tip" type="fixed">
    <parent link="thumb_distal"/>
    <child link="thumb_tip"/>
    <origin xyz="0.0260 0 0" rpy="0 0 0"/>
  </joint>
</robot>
