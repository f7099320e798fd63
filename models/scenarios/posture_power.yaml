# Issue 16 §1: the user asks for the power grasp on the posture channel
# (channel 0 at 0: the Barrett's spread 0, F1 and F2 side by side against
# F3), through an EMG-like noisy channel (sigma 0.05). posture_pinch.yaml is
# the same approach asking for the pinch; tests/scenario/posture_sweep.py
# runs both over many seeds.
name: posture-power
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
seed: 3
duration_s: 20
posture_channel:
  values: [0.0]
  noise: 0.05
expect:
  grasp_held: true
  max_allocations_after_arm: 0
  max_target_changes_per_s: 2
