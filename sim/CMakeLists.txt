# sim/: everything that stands in for the real world in a handsim session,
# one folder (and one library) per thing it simulates:
#   devices/   the devices behind the hal/ interfaces: the CAN bus and the
#              Barrett pucks on it, the tracker's serial stream, clocks and
#              the user's command inputs (hal only)
#   physics/   the hand touching the object: contact physics, and the motors
#              of the hands without a CAN model
#   session/   a whole session: scenarios, the scripted user, the hand rigs,
#              the runner (the real controller assembly on these devices),
#              its report and replay
#   handsim/   the executables: handsim and the HIL's handsim-pucks
#   allocation_counter/  the malloc-counting interposer (handsim, handctl,
#              tests)
add_subdirectory(devices)
add_subdirectory(physics)
add_subdirectory(session)
add_subdirectory(allocation_counter)
add_subdirectory(handsim)
