# Fault injection: the tracker goes silent while the user reaches for the
# grasp. The controller holds the posture and refuses "close" while the
# tracker is silent (the user presses again); once the stream is back the
# grasp goes ahead.
name: fault-tracker-silence
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
seed: 7
duration_s: 30
tracker:
  silences_s: [[2.35, 3.5]]   # begins as the user arrives at the grasp
expect:
  min_close_refused: 1
  lifecycle: armed
  grasp_held: true
  max_allocations_after_arm: 0
