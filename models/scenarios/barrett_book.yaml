# Paper §4: the Barrett hand on a book lying on the table.
name: barrett-book
hand: barrett
object: book
approaches_from: [[0, 0, 1], [1, 0, 1], [0, 1, 1]]
seed: 1
duration_s: 40
expect:
  # Measured at 6b6008c: the lift test holds the executed grasp (7.5 mm, 3.5 deg).
  grasp_held: true
  max_allocations_after_arm: 0
