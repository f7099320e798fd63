# The Robonaut hand holds the sphere (8 cm, 0.27 kg) from the side, on
# simulated motors with its backdrivable drive (20 N per fingertip).
# Measured at seed 1: held, 3.0 mm and 3.5 deg (epsilon 0.134); seeds 1-10
# from this side: 10 of 10 hold (2.6-3.2 mm, 3.3-3.8 deg). It is the only
# object the Robonaut holds in the sweep of the 12 built-in objects and several
# sides: on the others the planner shows no pre-shape in time or its grasp
# drops (the cylinder from the side, 10.1 mm; the capsule from above,
# 13.1 mm); its closings mostly end without force closure (grasp-tool plan
# --deterministic --work 20: 115 of 120 on the cylinder, 120 of 120 on the
# box). The executed middle finger ends about 0.26 rad further than the
# planned one (the simulated motors do not stop a finger at another finger).
name: robonaut-sphere
hand: robonaut
object: sphere
approaches_from: [[1, 0, 0]]
seed: 1
duration_s: 14
expect:
  grasp_held: true
  max_time_to_first_preshape_s: 5
  max_time_to_close_s: 10
  min_dofs_stopped_on_object: 1
  lifecycle: armed
  max_allocations_after_arm: 0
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
