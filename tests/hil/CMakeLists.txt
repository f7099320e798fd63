# tests/hil: hardware-in-the-loop on a real kernel virtual CAN. run-hil.sh
# boots Debian 12's stock kernel in qemu-system-x86_64 (TCG, no network) on an
# initramfs made from the binaries below, runs the firmware against the puck
# emulator process over vcan0 and checks the CAN logs (label hil).

# Host builds only: the guest is x86-64, and sanitizer runtimes would not fit
# the time budget under emulation.
if(CMAKE_CROSSCOMPILING OR HAND_SANITIZERS OR HAND_BUILD_FUZZERS)
  return()
endif()

# handsim-pucks (the puck emulator and tracker simulator as their own process)
# is defined in sim/handsim/.
add_test(NAME hil.firmware_on_vcan_in_qemu
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run-hil.sh
                 $<TARGET_FILE:handctl> $<TARGET_FILE:handsim-pucks> $<TARGET_FILE:drivers_tests>
                 ${PROJECT_SOURCE_DIR}/firmware/config/handctl.yaml ${HAND_DATA_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_BINARY_DIR}/hil-kernel)
# RUN_SERIAL: the emulated guest's two vCPUs take both cores; running it
# beside other tests would slow them and the guest's 10 ms reply deadline.
set_tests_properties(hil.firmware_on_vcan_in_qemu PROPERTIES
  LABELS hil TIMEOUT 600 RUN_SERIAL TRUE PROCESSORS 2)

# The HIL's scenario in handsim's lockstep on the host (seconds): its user
# must grasp and hold there too, so a HIL failure points at the guest path.
add_test(NAME hil.grasp_scenario_in_lockstep
         COMMAND $<TARGET_FILE:handsim> run ${CMAKE_CURRENT_SOURCE_DIR}/grasp.yaml --quiet)
set_tests_properties(hil.grasp_scenario_in_lockstep PROPERTIES LABELS scenario TIMEOUT 60)
