# Imperfect wrist input (issue 16 §2): records missing for up to 200 ms, two
# dropouts a second on average. The filter predicts across them; the
# controller never latches a fault for them (its tracker watchdog only
# refuses "close" while the stream is silent).
name: input-dropouts
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
seed: 3
duration_s: 40
tracker:
  dropout_rate_hz: 2.0
  max_dropout_s: 0.2
expect:
  lifecycle: armed
  max_time_to_close_s: 30
  max_target_changes_per_s: 3
  max_allocations_after_arm: 0
