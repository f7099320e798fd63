# Fault injection: finger 2's puck stops answering during the approach. The
# controller must latch the fault and stop (idle) the other motors.
name: fault-puck-loss
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
seed: 1
duration_s: 6
can:
  puck_silent_at_s: 1.0
  silent_puck: 1
expect:
  lifecycle: fault
  fault_reason: actuator_not_answering
  motors_stopped: true
  grasp_held: false
