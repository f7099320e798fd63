<?xml version="1.0"?>
<!-- Barrett BH8-280 hand, authored by this project from the BH8 manual's DH
     table as given in ../shared/reference/devices.md (Aw 25, A1 50, A2 70,
     A3 50, Dw 84 mm, Phi3 = 42 deg; theta1 = r*spread - j*90 deg with
     r = {-1, 1, 0}, j = {1, 1, -1}). No GraspIt! or Robotnik file copied.

     Frames: the root link "palm" is the hand frame, origin at the wrist
     mount, z out of the palm. Each link frame sits on the joint that moves
     it, with x along the link (DH x_i), so the DH chain is
     Rz(theta1) Tx(A1) Rx(90) Rz(theta2) Tx(A2) Rz(42 deg + theta3) Tx(A3).
     Joint zero = the manual's zero: fingers flat, pointing radially out.
     D3 (9.5 mm) is not in the chain: read as a lateral offset along the
     hinge axis it would move the tip off the finger's mid-plane; we take
     it as the radius of the fingertip rounding (see the distal box below).

     Collision boxes: sized from the BH8-282 meshes in
     ../shared/models/barrett_hand_description (knuckle 77 x 24.6 mm,
     proximal 85 x 27.5 x 21 mm, distal 69 x 19.9 x 23 mm: the mesh reaches
     58.9 mm along the link, i.e. A3 = 50 mm to the centre of the 9.5 mm
     fingertip rounding, which is how we read D3 = 9.5 mm); the palm is the
     282's 89 mm square, made 83.5 mm high to meet the 280's Dw = 84 mm.
     Mimic tags give the pre-breakaway coupling to plain URDF tools; the
     hand description (barrett.yaml) drives the joints itself. -->
<robot name="barrett">
  <link name="palm">
    <collision>
      <origin xyz="0 0 0.04175" rpy="0 0 0"/>
      <geometry><box size="0.089 0.089 0.0835"/></geometry>
    </collision>
  </link>
  <link name="f1_knuckle">
    <collision>
      <origin xyz="0.0265 0 0.0055" rpy="0 0 0"/>
      <geometry><box size="0.077 0.0246 0.019"/></geometry>
    </collision>
  </link>
  <joint name="f1_spread" type="revolute">
    <parent link="palm"/><child link="f1_knuckle"/>
    <origin xyz="-0.025 0 0.084" rpy="0 0 -1.570796327"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="3.141592654" effort="2" velocity="1"/>
  </joint>
  <link name="f1_proximal">
    <collision>
      <origin xyz="0.0325 0.00125 0" rpy="0 0 0"/>
      <geometry><box size="0.085 0.0275 0.021"/></geometry>
    </collision>
  </link>
  <joint name="f1_proximal" type="revolute">
    <parent link="f1_knuckle"/><child link="f1_proximal"/>
    <origin xyz="0.05 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.443460953" effort="2" velocity="1"/>
  </joint>
  <link name="f1_distal">
    <collision>
      <origin xyz="0.025 0.00045 0" rpy="0 0 0"/>
      <geometry><box size="0.069 0.0199 0.023"/></geometry>
    </collision>
  </link>
  <joint name="f1_distal" type="revolute">
    <parent link="f1_proximal"/><child link="f1_distal"/>
    <origin xyz="0.07 0 0" rpy="0 0 0.733038286"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.837758041" effort="2" velocity="1"/>
    <mimic joint="f1_proximal" multiplier="0.333333333333" offset="0"/>
  </joint>
  <link name="f2_knuckle">
    <collision>
      <origin xyz="0.0265 0 0.0055" rpy="0 0 0"/>
      <geometry><box size="0.077 0.0246 0.019"/></geometry>
    </collision>
  </link>
  <joint name="f2_spread" type="revolute">
    <parent link="palm"/><child link="f2_knuckle"/>
    <origin xyz="0.025 0 0.084" rpy="0 0 -1.570796327"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="3.141592654" effort="2" velocity="1"/>
    <mimic joint="f1_spread" multiplier="1" offset="0"/>
  </joint>
  <link name="f2_proximal">
    <collision>
      <origin xyz="0.0325 0.00125 0" rpy="0 0 0"/>
      <geometry><box size="0.085 0.0275 0.021"/></geometry>
    </collision>
  </link>
  <joint name="f2_proximal" type="revolute">
    <parent link="f2_knuckle"/><child link="f2_proximal"/>
    <origin xyz="0.05 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.443460953" effort="2" velocity="1"/>
  </joint>
  <link name="f2_distal">
    <collision>
      <origin xyz="0.025 0.00045 0" rpy="0 0 0"/>
      <geometry><box size="0.069 0.0199 0.023"/></geometry>
    </collision>
  </link>
  <joint name="f2_distal" type="revolute">
    <parent link="f2_proximal"/><child link="f2_distal"/>
    <origin xyz="0.07 0 0" rpy="0 0 0.733038286"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.837758041" effort="2" velocity="1"/>
    <mimic joint="f2_proximal" multiplier="0.333333333333" offset="0"/>
  </joint>
  <link name="f3_knuckle">
    <collision>
      <origin xyz="0.0265 0 0.0055" rpy="0 0 0"/>
      <geometry><box size="0.077 0.0246 0.019"/></geometry>
    </collision>
  </link>
  <joint name="f3_base" type="fixed">
    <parent link="palm"/><child link="f3_knuckle"/>
    <origin xyz="0 0 0.084" rpy="0 0 1.570796327"/>
  </joint>
  <link name="f3_proximal">
    <collision>
      <origin xyz="0.0325 0.00125 0" rpy="0 0 0"/>
      <geometry><box size="0.085 0.0275 0.021"/></geometry>
    </collision>
  </link>
  <joint name="f3_proximal" type="revolute">
    <parent link="f3_knuckle"/><child link="f3_proximal"/>
    <origin xyz="0.05 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.443460953" effort="2" velocity="1"/>
  </joint>
  <link name="f3_distal">
    <collision>
      <origin xyz="0.025 0.00045 0" rpy="0 0 0"/>
      <geometry><box size="0.069 0.0199 0.023"/></geometry>
    </collision>
  </link>
  <joint name="f3_distal" type="revolute">
    <parent link="f3_proximal"/><child link="f3_distal"/>
    <origin xyz="0.07 0 0" rpy="0 0 0.733038286"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.837758041" effort="2" velocity="1"/>
    <mimic joint="f3_proximal" multiplier="0.333333333333" offset="0"/>
  </joint>
</robot>
