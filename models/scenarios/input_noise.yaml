# Imperfect wrist input (issue 16 §2): a tracker at the issue's worst noise,
# 10 mm and 3 deg per axis. The wrist filter estimates the noise from the
# stream and smooths it; the planner widens what it counts as a new approach
# by the estimate's uncertainty, so the pre-shape's target does not flicker.
name: input-noise
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
seed: 3
duration_s: 40
tracker:
  position_noise_m: 0.010
  angle_noise_rad: 0.0524
expect:
  lifecycle: armed
  max_time_to_close_s: 30
  max_target_changes_per_s: 3
  max_allocations_after_arm: 0
