# Paper §4: the Barrett hand on the model airplane, from above and above-side.
name: barrett-airplane
hand: barrett
object: airplane
approaches_from: [[0, 0, 1], [1, 0, 1], [0, 1, 1]]
seed: 1
duration_s: 40
expect:
  # Measured at 6b6008c: the lift test holds the executed grasp (9.0 mm, 5.5 deg).
  grasp_held: true
  max_time_to_first_preshape_s: 5
  max_allocations_after_arm: 0
