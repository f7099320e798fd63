# The Robonaut hand on the flask on its stand, from the side, then from above,
# on simulated motors (no CAN model).
# What is checked, and all that is claimed: the session runs armed on the
# simulated motors with no allocation and no overrun after arming. Whether the
# planner finds a grasp here changed with the planner work of 2026-12-13: at
# 01:50 (seed 1) the side approach showed a pre-shape and closed, six DOFs
# stopping on the flask; at 02:15 no pre-shape appeared for the Robonaut on
# the flask, mug, cylinder or book from any axis (seeds 1-4 on the flask);
# at 02:20 the side approach closed again. So no pre-shape, close or hold is
# claimed. No lift test is run for hands without a CAN model (see
# human_cylinder.yaml).
name: robonaut-flask
hand: robonaut
object: flask
approaches_from: [[1, 0, 0], [0, 0, 1]]
seed: 1
duration_s: 20
expect:
  lifecycle: armed
  max_allocations_after_arm: 0
  max_overruns: 0
# The controller for this hand: handctl.yaml with the hand's own DOFs (the
# model's names, order and limits; fingers open at the lower limit and track
# at 2 rad/s, as the Barrett's fingers do).
controller:
  hand:
    dofs:
      - {name: wrist_pitch, min_rad: -0.8, max_rad: 0.8, open_rad: -0.8, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: wrist_yaw, min_rad: -0.5, max_rad: 0.5, open_rad: -0.5, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: index_abd, min_rad: -0.3, max_rad: 0.3, open_rad: -0.3, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: index_mcp, min_rad: -0.1, max_rad: 1.57, open_rad: -0.1, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: index_pip, min_rad: 0, max_rad: 1.57, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: middle_abd, min_rad: -0.3, max_rad: 0.3, open_rad: -0.3, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: middle_mcp, min_rad: -0.1, max_rad: 1.57, open_rad: -0.1, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: middle_pip, min_rad: 0, max_rad: 1.57, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: ring, min_rad: 0, max_rad: 1.57, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: little, min_rad: 0, max_rad: 1.57, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: thumb_roll, min_rad: -0.3, max_rad: 1.2, open_rad: -0.3, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: thumb_pitch, min_rad: -1.2, max_rad: 0.3, open_rad: -1.2, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: thumb_mcp, min_rad: 0, max_rad: 1.4, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: palm_cup, min_rad: 0, max_rad: 0.6, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
