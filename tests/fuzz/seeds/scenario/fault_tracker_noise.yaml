# Fault injection: a noisy tracker (1 mm and 0.5 deg per axis) that also
# drops one byte in a thousand. The parser resynchronises, the controller
# stays armed and the user still gets to close on a grasp. (Whether that
# grasp holds depends on which solution the noisy wrist selects; the lift
# test is reported, not expected.)
name: fault-tracker-noise
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
seed: 3
duration_s: 30
tracker:
  position_noise_m: 0.001
  angle_noise_rad: 0.0087
  byte_drop_probability: 0.001
expect:
  lifecycle: armed
  max_time_to_close_s: 20
  max_allocations_after_arm: 0
