# The DLR hand (12 DOFs) holds the box (6 x 8 x 12 cm, 0.58 kg) from the
# side, on simulated motors with its backdrivable drive (30 N per fingertip).
# Measured at seed 1: held, 2.9 mm and 2.7 deg (epsilon 0.167); seeds 1-10
# from this side: 10 of 10 hold (2.1-3.0 mm, 2.7-4.1 deg). Chosen from a
# sweep because it holds (the DLR hand drops the cylinder, dlr_cylinder.yaml).
name: dlr-box
hand: dlr
object: box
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
      - {name: f1_abd, min_rad: -0.3, max_rad: 0.3, open_rad: -0.3, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: f1_mcp, min_rad: -0.1, max_rad: 1.57, open_rad: -0.1, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: f1_pip, min_rad: 0, max_rad: 1.57, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: f2_abd, min_rad: -0.3, max_rad: 0.3, open_rad: -0.3, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: f2_mcp, min_rad: -0.1, max_rad: 1.57, open_rad: -0.1, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: f2_pip, min_rad: 0, max_rad: 1.57, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: f3_abd, min_rad: -0.3, max_rad: 0.3, open_rad: -0.3, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: f3_mcp, min_rad: -0.1, max_rad: 1.57, open_rad: -0.1, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: f3_pip, min_rad: 0, max_rad: 1.57, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: thumb_abd, min_rad: -0.3, max_rad: 0.3, open_rad: -0.3, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: thumb_mcp, min_rad: -0.1, max_rad: 1.57, open_rad: -0.1, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: thumb_pip, min_rad: 0, max_rad: 1.57, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
