# Barrett BH8-280 hand description (this project's own file).
# Sources: ../shared/reference/devices.md sections A-B (DH table, 140 deg
# inner-link range, 48 deg fingertip range, coupling and TorqueSwitch
# breakaway) and ../shared/reference/graspit-planner.md sections 3 and 5
# (DOF types, eigengrasps and origin, 19 virtual contacts, friction).
name: barrett
urdf: barrett.urdf

# Four DOFs. Finger DOF = inner-link (proximal) angle, range 0-140 deg (the
# manual; GraspIt! allows 144 deg). Before breakaway the distal joint is
# exactly 1/3 of it (motor/375 vs motor/125); the 42 deg DH offset Phi3 is
# in the URDF joint origin, so the coupling offset is 0. After breakaway
# the proximal link freezes and the distal follows motor/93.75 - theta2,
# i.e. it moves at 125/93.75 = 4/3 per unit of DOF travel.
dofs:
  # Spread: F1 and F2 turn in opposite directions (their URDF axes are
  # -z and +z), both at ratio 1. It does not move while closing (GraspIt!
  # gives it velocity 0), so closing_velocity is 0.
  - name: spread
    type: rigid
    limits: [0, 3.141592654]
    closing_velocity: 0.0
    joints:
      - {joint: f1_spread, ratio: 1}
      - {joint: f2_spread, ratio: 1}
  - name: f1
    type: breakaway
    limits: [0, 2.443460953]
    closing_velocity: 1.0
    joints:
      - {joint: f1_proximal, ratio: 1, freezes_on_breakaway: true}
      - {joint: f1_distal, ratio: 0.333333333333, ratio_after_breakaway: 1.333333333333}
  - name: f2
    type: breakaway
    limits: [0, 2.443460953]
    closing_velocity: 1.0
    joints:
      - {joint: f2_proximal, ratio: 1, freezes_on_breakaway: true}
      - {joint: f2_distal, ratio: 0.333333333333, ratio_after_breakaway: 1.333333333333}
  - name: f3
    type: breakaway
    limits: [0, 2.443460953]
    closing_velocity: 1.0
    joints:
      - {joint: f3_proximal, ratio: 1, freezes_on_breakaway: true}
      - {joint: f3_distal, ratio: 0.333333333333, ratio_after_breakaway: 1.333333333333}

# graspit-planner.md section 5 (barrett_eigen.xml): EG0 spread only, EG1
# the three fingers together (normalised to 1/sqrt 3 each). Amplitude
# limits are left out, so the loader derives the range that keeps origin +
# a e inside the DOF limits.
eigengrasps:
  origin: [1.13, 0.79, 0.79, 0.79]
  basis:
    - {direction: [1, 0, 0, 0], eigenvalue: 0.51}
    - {direction: [0, 1, 1, 1], eigenvalue: 0.25}

# 19 virtual contacts as in GraspIt!'s all_16_contacts.xml (which holds 19):
# 4 on the palm (x = +-20 mm; y = +10.4 / -9.6 mm, mirrored in y because
# our F3 sits on +y, GraspIt!'s on -y), 2 on each of the 6 phalanges on
# their inner faces, 3 fingertips. Palm and phalanges: friction 0.2, soft
# (GraspIt!'s 20-edge cones); fingertips: friction 1.0, hard (8 edges).
# Positions on the phalanges are ours (link-frame inner faces of the
# collision boxes; fingertips on the 9.5 mm rounding at 45 deg). Normals
# point out of the link.
virtual_contacts:
  - {link: palm, finger: -1, position: [0.02, 0.0104, 0.0835], normal: [0, 0, 1], friction: 0.2, soft: true}
  - {link: palm, finger: -1, position: [-0.02, 0.0104, 0.0835], normal: [0, 0, 1], friction: 0.2, soft: true}
  - {link: palm, finger: -1, position: [0.02, -0.0096, 0.0835], normal: [0, 0, 1], friction: 0.2, soft: true}
  - {link: palm, finger: -1, position: [-0.02, -0.0096, 0.0835], normal: [0, 0, 1], friction: 0.2, soft: true}
  - {link: f1_proximal, finger: 0, position: [0.025, 0.015, 0], normal: [0, 1, 0], friction: 0.2, soft: true}
  - {link: f1_proximal, finger: 0, position: [0.05, 0.015, 0], normal: [0, 1, 0], friction: 0.2, soft: true}
  - {link: f1_distal, finger: 0, position: [0.015, 0.0104, 0], normal: [0, 1, 0], friction: 0.2, soft: true}
  - {link: f1_distal, finger: 0, position: [0.032, 0.0104, 0], normal: [0, 1, 0], friction: 0.2, soft: true}
  - {link: f2_proximal, finger: 1, position: [0.025, 0.015, 0], normal: [0, 1, 0], friction: 0.2, soft: true}
  - {link: f2_proximal, finger: 1, position: [0.05, 0.015, 0], normal: [0, 1, 0], friction: 0.2, soft: true}
  - {link: f2_distal, finger: 1, position: [0.015, 0.0104, 0], normal: [0, 1, 0], friction: 0.2, soft: true}
  - {link: f2_distal, finger: 1, position: [0.032, 0.0104, 0], normal: [0, 1, 0], friction: 0.2, soft: true}
  - {link: f3_proximal, finger: 2, position: [0.025, 0.015, 0], normal: [0, 1, 0], friction: 0.2, soft: true}
  - {link: f3_proximal, finger: 2, position: [0.05, 0.015, 0], normal: [0, 1, 0], friction: 0.2, soft: true}
  - {link: f3_distal, finger: 2, position: [0.015, 0.0104, 0], normal: [0, 1, 0], friction: 0.2, soft: true}
  - {link: f3_distal, finger: 2, position: [0.032, 0.0104, 0], normal: [0, 1, 0], friction: 0.2, soft: true}
  - {link: f1_distal, finger: 0, position: [0.0567, 0.0067, 0], normal: [0.7071068, 0.7071068, 0], friction: 1.0, soft: false}
  - {link: f2_distal, finger: 1, position: [0.0567, 0.0067, 0], normal: [0.7071068, 0.7071068, 0], friction: 1.0, soft: false}
  - {link: f3_distal, finger: 2, position: [0.0567, 0.0067, 0], normal: [0.7071068, 0.7071068, 0], friction: 1.0, soft: false}

# Palm surface centre, z out of the palm: the approach direction.
palm:
  link: palm
  approach: {xyz: [0, 0, 0.0835], rpy: [0, 0, 0]}
  material: plastic
# The real fingertips are covered in a grippy pad; GraspIt! treats them as
# rubber-like (friction 1.0 in the fingertip virtual contacts).
fingertip_material: rubber

# Finger drive (lift test): each finger joint is driven through a worm into
# a worm gear (devices.md section B), which self-locks: the finger closes
# further under its torque, but the object cannot push it back open (the
# finger pucks run with HOLD = 0 and a closed hand still holds). Closing
# torque 0.5 N m per joint: a proximal link cannot press harder than the
# TorqueSwitch breakaway torque (breakAwayTorque 0.5, devices.md), and
# 0.5 N m at the fingertip joint is inside the strain gauge's +-1 N m and
# below the 1.14 N m at which the firmware relieves the load. (The URDF's
# effort of 2 N m is not used.)
finger_drive: {type: self_locking, joint_torque_nm: 0.5}

# DH fingertip point: A3 along the distal link (centre of the rounding).
fingertips:
  - {link: f1_distal, point: [0.05, 0, 0]}
  - {link: f2_distal, point: [0.05, 0, 0]}
  - {link: f3_distal, point: [0.05, 0, 0]}

# The proximal links hinge on the palm's edge and their boxes overlap the
# palm box near the axis by design; the real links clear the palm there.
self_collision_ignore:
  - [palm, f1_proximal]
  - [palm, f2_proximal]
  - [palm, f3_proximal]
