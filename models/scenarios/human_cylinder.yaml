# The 20-DOF human hand model on the cylinder, from above, then from the
# side. It has no CAN model: the controller drives simulated motors that move
# each DOF directly and stop it where its links touch the cylinder.
# What is checked, and all that is claimed: the planner shows a pre-shape, the
# user closes on it, and the fingers close onto the cylinder and stop there
# (min_dofs_stopped_on_object). No hold is claimed: with the planner's hold
# check (4d27c5f) seed 1's grasp holds, but of seeds 1-5 only 1 and 3 do
# (2, 4 and 5 show their first held pre-shape at 11.6-18 s and never close
# in time). Before the check, seed 1's cylinder (0.58 kg) slipped 10.2 mm,
# 12.3 degrees. The lighter sphere and capsule hold (human_sphere.yaml,
# human_capsule.yaml).
# (On the mug, the planner of
# 2026-12-13 02:15 showed no pre-shape from above or the side at seed 1; at
# 01:50 it did.)
name: human-cylinder
hand: human
object: cylinder
approaches_from: [[0, 0, 1], [1, 0, 0]]
seed: 1
duration_s: 25
expect:
  max_time_to_first_preshape_s: 5
  max_time_to_close_s: 12
  min_dofs_stopped_on_object: 6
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
