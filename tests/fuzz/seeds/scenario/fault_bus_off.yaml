# Fault injection: the host's CAN controller goes bus-off during the
# approach. The controller must latch the bus fault (nothing can be sent;
# the pucks keep their last PID hold).
name: fault-bus-off
hand: barrett
object: cylinder
approaches_from: [[0, 0, 1]]
seed: 1
duration_s: 6
can:
  bus_off_at_s: 1.0
expect:
  lifecycle: fault
  fault_reason: actuator_bus_fault
  grasp_held: false
