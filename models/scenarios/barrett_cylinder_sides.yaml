# The Barrett hand on the built-in cylinder from the side. Measured: no
# pre-shape from +y within the 8 s approach timeout, so the user moves over
# to +x and gets one there; that side grasp fails the lift test (reported,
# not expected).
name: barrett-cylinder-sides
hand: barrett
object: cylinder
approaches_from: [[0, 1, 0], [1, 0, 0], [0, 0, 1]]
seed: 1
duration_s: 40
expect:
  # Measured at 6b6008c: the lift test holds the executed grasp (2.0 mm, 2.9 deg).
  grasp_held: true
  max_time_to_first_preshape_s: 20
  max_time_to_close_s: 30
  max_allocations_after_arm: 0
