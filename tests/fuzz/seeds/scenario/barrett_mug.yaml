# Paper §4: the Barrett hand on a mug, from above, then from two sides.
name: barrett-mug
hand: barrett
object: mug
approaches_from: [[0, 0, 1], [1, 0, 0], [0, 1, 0]]
seed: 1
duration_s: 40
expect:
  # Measured at 6b6008c: the lift test holds the executed grasp (2.0 mm, 6.9 deg).
  grasp_held: true
  max_time_to_first_preshape_s: 5
  max_allocations_after_arm: 0
