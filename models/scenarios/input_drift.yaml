# Imperfect wrist input (issue 16 §2): the measured position drifts 5 mm/s
# (the issue's worst) along a random direction. The controller cannot see a
# drift in the stream itself: what it plans for is offset from where the hand
# is. The user aligns the hand the controller shows with the grasp it shows
# (the paper's screen), and so corrects for the drift without knowing it.
name: input-drift
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
seed: 3
duration_s: 40
user:
  follows_display: true
tracker:
  drift_m_per_s: 0.005
expect:
  lifecycle: armed
  max_time_to_close_s: 30
  max_target_changes_per_s: 3
  max_allocations_after_arm: 0
