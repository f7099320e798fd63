# The Robonaut hand on the flask on its stand, from the side, on simulated
# motors (no CAN model). From above, and on the mug, cylinder, book and
# airplane from any of the three axes, the planner showed no pre-shape within
# the 8 s approach timeout at seed 1 (measured); from the flask's side it does.
# What is checked, and all that is claimed: a pre-shape is shown, the user
# closes on it, and the fingers close onto the flask and stop there. Whether
# the grasp would hold is not tested: the lift test runs for the Barrett only
# (see human_mug.yaml); the report's lift_test is null.
name: robonaut-flask
hand: robonaut
object: flask
approaches_from: [[1, 0, 0]]
seed: 1
duration_s: 25
expect:
  max_time_to_first_preshape_s: 6
  max_time_to_close_s: 12
  min_dofs_stopped_on_object: 3
  lifecycle: armed
  max_allocations_after_arm: 0
