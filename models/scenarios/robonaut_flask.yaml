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
