# Cross build for a 32-bit ARM prosthesis computer (Debian armhf, ARMv7 + VFPv3).
set(CMAKE_SYSTEM_PROCESSOR arm)
set(HAND_CROSS_TRIPLET arm-linux-gnueabihf)
set(HAND_DEB_ARCHITECTURE armhf)
set(HAND_QEMU_NAME qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/debian-cross.cmake)
