# Issue 16 §1: the user asks for the pinch on the posture channel
# (channel 0 at 1: the Barrett's spread 180 deg, F1 facing F2), through an
# EMG-like noisy channel (sigma 0.05). posture_power.yaml is the same
# approach asking for the power grasp; tests/scenario/posture_sweep.py
# runs both over many seeds.
name: posture-pinch
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
seed: 3
duration_s: 20
posture_channel:
  values: [1.0]
  noise: 0.05
expect:
  grasp_held: true
  max_allocations_after_arm: 0
  max_target_changes_per_s: 2
