# Imperfect wrist input (issue 16 §2): the wrist follows the user's intent
# through a second-order lag, 1.5 Hz with damping 0.4 (about 25 % overshoot),
# as an arm under indirect neural control does.
name: input-arm-lag
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
seed: 3
duration_s: 40
user:
  arm_lag: {natural_frequency_hz: 1.5, damping_ratio: 0.4}
expect:
  lifecycle: armed
  max_time_to_close_s: 30
  max_target_changes_per_s: 3
  max_allocations_after_arm: 0
