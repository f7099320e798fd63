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
  # Begins just before the user arrives at the grasp (close first pressed at
  # 1.78 s without the silence, seed 7, since the planner changes of
  # 2026-12-13; it was 2.35 s before).
  silences_s: [[1.6, 2.8]]
expect:
  min_close_refused: 1
  lifecycle: armed
  grasp_held: true
  max_allocations_after_arm: 0
