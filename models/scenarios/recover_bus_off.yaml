# Recovery after bus-off: the host's CAN controller goes bus-off during the
# approach (actuator_bus_fault latched). The gesture is refused while the bus
# is off and accepted once it is error-active again and the pucks answer.
name: recover-bus-off
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
seed: 7
duration_s: 8
can:
  bus_off_at_s: 1.0
  bus_recovered_at_s: 3.0
user:
  recovery_gestures_at_s: [2.0, 4.0]
expect:
  lifecycle: armed
  recoveries: 1
  recoveries_refused: 1
  max_allocations_after_arm: 0
