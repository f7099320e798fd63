# Paper §4: the Barrett hand on the flask standing on a narrow stand (a
# finger can go under it), approached from the side, then from above.
name: barrett-flask-stand
hand: barrett
object: flask
approaches_from: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
seed: 1
duration_s: 40
expect:
  # Measured at 6b6008c: the lift test holds the executed grasp (8.1 mm, 4.8 deg).
  grasp_held: true
  max_allocations_after_arm: 0
