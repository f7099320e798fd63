# The 20-DOF human hand model on the cylinder, from above, then from the
# side. It has no CAN model: the controller drives simulated motors that move
# each DOF directly and stop it where its links touch the cylinder.
# What is checked, and all that is claimed: the planner shows a pre-shape, the
# user closes on it, and the fingers close onto the cylinder and stop there
# (min_dofs_stopped_on_object). No hold is claimed: the lift test runs on
# the executed grasp and, at seed 1, the cylinder slips (13.5 mm, 16 degrees).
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
