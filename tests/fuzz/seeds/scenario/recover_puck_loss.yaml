# Recovery after a latched fault, without a restart: finger 2's puck stops
# answering during the approach and the controller latches
# actuator_not_answering. The user makes the recovery gesture (three "open"
# presses within 2 s, handctl.yaml's recovery keys) while the puck is still
# silent: refused. Once it answers again the same gesture clears the fault,
# re-arms, and the fingers open from where they stopped (no jump).
name: recover-puck-loss
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
seed: 7
duration_s: 8
can:
  puck_silent_at_s: 1.0
  silent_puck: 1
  puck_back_at_s: 3.0
user:
  recovery_gestures_at_s: [2.0, 4.0]
expect:
  lifecycle: armed
  recoveries: 1
  recoveries_refused: 1
  max_allocations_after_arm: 0
