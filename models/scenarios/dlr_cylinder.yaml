# The DLR hand (12 DOFs, four fingers) on the cylinder, from above, then from
# the side, on simulated motors (no CAN model): each DOF moves directly and
# stops where its links touch the cylinder.
# What is checked: a pre-shape is shown, the user closes on it, the fingers
# close onto the cylinder and stop there, and the executed grasp holds the
# lift test. Since the planner's hold check (planner.hold_check, 4d27c5f) it
# shows only grasps its lift test held, and seeds 1-5 all hold (before it,
# seed 1's shown grasp let the cylinder turn 15.1 degrees). The box and
# sphere hold too (dlr_box.yaml, dlr_sphere.yaml).
name: dlr-cylinder
hand: dlr
object: cylinder
approaches_from: [[0, 0, 1], [1, 0, 0]]
seed: 1
duration_s: 25
expect:
  grasp_held: true
  max_time_to_first_preshape_s: 5
  max_time_to_close_s: 12
  min_dofs_stopped_on_object: 4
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
