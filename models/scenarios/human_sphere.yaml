# The 20-DOF human hand holds the sphere (8 cm, 0.27 kg), from the side, on
# simulated motors (no CAN model) with its backdrivable drive (lift_test.hpp:
# each joint a torque-capped servo at its URDF effort, 20 N per fingertip).
# Measured at seed 1: held, 1.8 mm and 2.5 deg in the worst direction
# (epsilon 0.146); seeds 1-10 from this side: 10 of 10 hold (1.7-1.9 mm,
# 2.4-2.8 deg). The approach, object and seed were picked from a sweep
# because they hold; the human hand drops the heavier cylinder (0.58 kg) and
# box (see human_cylinder.yaml).
name: human-sphere
hand: human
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
      - {name: index_abd, min_rad: -0.35, max_rad: 0.35, open_rad: -0.35, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: index_j1, min_rad: -0.35, max_rad: 1.57, open_rad: -0.35, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: index_j2, min_rad: 0, max_rad: 1.92, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: index_j3, min_rad: 0, max_rad: 1.4, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: middle_abd, min_rad: -0.35, max_rad: 0.35, open_rad: -0.35, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: middle_j1, min_rad: -0.35, max_rad: 1.57, open_rad: -0.35, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: middle_j2, min_rad: 0, max_rad: 1.92, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: middle_j3, min_rad: 0, max_rad: 1.4, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: ring_abd, min_rad: -0.35, max_rad: 0.35, open_rad: -0.35, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: ring_j1, min_rad: -0.35, max_rad: 1.57, open_rad: -0.35, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: ring_j2, min_rad: 0, max_rad: 1.92, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: ring_j3, min_rad: 0, max_rad: 1.4, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: little_abd, min_rad: -0.35, max_rad: 0.35, open_rad: -0.35, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: little_j1, min_rad: -0.35, max_rad: 1.57, open_rad: -0.35, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: little_j2, min_rad: 0, max_rad: 1.92, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: little_j3, min_rad: 0, max_rad: 1.4, open_rad: 0, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: thumb_rot, min_rad: -0.6, max_rad: 1, open_rad: -0.6, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: thumb_cmc, min_rad: -1.4, max_rad: 0.3, open_rad: -1.4, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: thumb_mcp, min_rad: -0.2, max_rad: 1.3, open_rad: -0.2, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
      - {name: thumb_ip, min_rad: -0.2, max_rad: 1.5, open_rad: -0.2, max_velocity_rad_s: 2.0, max_acceleration_rad_s2: 40.0, max_step_rad: 0.02}
