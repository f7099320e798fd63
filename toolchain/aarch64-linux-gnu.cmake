# Cross build for a 64-bit ARM prosthesis computer (Debian arm64).
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(HAND_CROSS_TRIPLET aarch64-linux-gnu)
set(HAND_DEB_ARCHITECTURE arm64)
set(HAND_QEMU_NAME qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/debian-cross.cmake)
