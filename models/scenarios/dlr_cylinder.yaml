# The DLR hand (12 DOFs, four fingers) on the cylinder, from above, then from
# the side, on simulated motors (no CAN model): each DOF moves directly and
# stops where its links touch the cylinder.
# What is checked, and all that is claimed: a pre-shape is shown, the user
# closes on it, and the fingers close onto the cylinder and stop there. No
# hold is claimed: the lift test runs on the executed grasp and, at seed 1,
# the cylinder slips (13.5 mm, 15 degrees).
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
