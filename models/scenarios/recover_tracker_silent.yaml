# Recovery needs the tracker too: a puck is lost and comes back, but the
# tracker is silent when the user makes the gesture, so it is refused
# (tracker_silent); once the stream is back the next gesture re-arms.
name: recover-tracker-silent
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
seed: 7
duration_s: 8
can:
  puck_silent_at_s: 1.0
  silent_puck: 1
  puck_back_at_s: 2.0
tracker:
  silences_s: [[2.5, 4.5]]
user:
  recovery_gestures_at_s: [3.0, 5.0]
expect:
  lifecycle: armed
  recoveries: 1
  recoveries_refused: 1
  max_allocations_after_arm: 0
