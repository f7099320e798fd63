# The DLR hand (12 DOFs, four fingers) on the cylinder, from above, then from
# the side, on simulated motors (no CAN model): each DOF moves directly and
# stops where its links touch the cylinder.
# What is checked, and all that is claimed: a pre-shape is shown, the user
# closes on it, and the fingers close onto the cylinder and stop there. No
# hold is claimed: the lift test runs on the executed grasp and, at seed 1,
# the cylinder slips (7.8 mm but 15.1 degrees with the backdrivable servo
# drive of lift_test.hpp and the user closing within 0.002 rad of the plan;
# 8.0 mm, 15.2 degrees at the old 0.05 rad). The box and sphere hold
# (dlr_box.yaml, dlr_sphere.yaml).
name: dlr-cylinder
hand: dlr
object: cylinder
approaches_from: [[0, 0, 1], [1, 0, 0]]
seed: 1
duration_s: 25
expect:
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
