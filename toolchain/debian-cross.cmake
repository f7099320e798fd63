# Shared part of the cross toolchain files for the prosthesis computer: the
# Debian cross compiler for HAND_CROSS_TRIPLET, target libraries from a sysroot
# of Debian HAND_DEB_ARCHITECTURE packages unpacked under build/ (made by
# toolchain/make-sysroot.sh, run from here on the first configure), and
# qemu-user as the emulator so ctest runs the target's tests on this machine.

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${HAND_CROSS_TRIPLET}-gcc)
set(CMAKE_CXX_COMPILER ${HAND_CROSS_TRIPLET}-g++)
# Debian's multiarch folders (lib/<triplet>, lib/<triplet>/cmake) are searched.
set(CMAKE_LIBRARY_ARCHITECTURE ${HAND_CROSS_TRIPLET})
set(HAND_DEB_ARCHITECTURE ${HAND_DEB_ARCHITECTURE} CACHE STRING "Debian architecture of the package" FORCE)

# The sysroot lives in the build tree, shared by every build folder of this
# architecture; HAND_SYSROOT in the environment overrides it.
if(DEFINED ENV{HAND_SYSROOT})
  set(HAND_SYSROOT $ENV{HAND_SYSROOT})
else()
  cmake_path(SET HAND_SYSROOT NORMALIZE "${CMAKE_CURRENT_LIST_DIR}/../build/sysroot-${HAND_DEB_ARCHITECTURE}")
endif()

# Once per configure, not again for each try_compile (the stamp makes the
# script itself cheap, but try_compile projects have no business running it).
get_property(hand_in_try_compile GLOBAL PROPERTY IN_TRY_COMPILE)
if(NOT hand_in_try_compile)
  execute_process(
    COMMAND ${CMAKE_CURRENT_LIST_DIR}/make-sysroot.sh ${HAND_DEB_ARCHITECTURE} ${HAND_SYSROOT}
    RESULT_VARIABLE hand_sysroot_result)
  if(NOT hand_sysroot_result EQUAL 0)
    message(FATAL_ERROR "toolchain: making the ${HAND_DEB_ARCHITECTURE} sysroot in ${HAND_SYSROOT} "
                        "failed (${hand_sysroot_result}); run toolchain/make-sysroot.sh "
                        "${HAND_DEB_ARCHITECTURE} ${HAND_SYSROOT} to see why")
  endif()
endif()

# Libraries, headers and CMake packages come only from the sysroot and the
# cross toolchain's own folder; programs from the host.
set(CMAKE_FIND_ROOT_PATH ${HAND_SYSROOT} /usr/${HAND_CROSS_TRIPLET})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# Debian's .pc files say prefix=/usr; the sysroot prefix is added by pkg-config.
set(ENV{PKG_CONFIG_SYSROOT_DIR} ${HAND_SYSROOT})
set(ENV{PKG_CONFIG_LIBDIR}
    "${HAND_SYSROOT}/usr/lib/${HAND_CROSS_TRIPLET}/pkgconfig:${HAND_SYSROOT}/usr/share/pkgconfig")

# The sysroot's library folders act as the target's default library path:
# CMake packages name some libraries bare (assimp links "minizip"), and shared
# libraries need each other at link time (libassimp needs libdraco, libz...).
set(hand_sysroot_libs "${HAND_SYSROOT}/usr/lib/${HAND_CROSS_TRIPLET}:${HAND_SYSROOT}/lib/${HAND_CROSS_TRIPLET}")
set(hand_sysroot_link_flags
    "-L${HAND_SYSROOT}/usr/lib/${HAND_CROSS_TRIPLET} -L${HAND_SYSROOT}/lib/${HAND_CROSS_TRIPLET} -Wl,-rpath-link,${hand_sysroot_libs}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${hand_sysroot_link_flags}")
set(CMAKE_SHARED_LINKER_FLAGS_INIT "${hand_sysroot_link_flags}")

find_program(HAND_QEMU ${HAND_QEMU_NAME})
if(NOT HAND_QEMU)
  message(FATAL_ERROR "toolchain: ${HAND_QEMU_NAME} not found; install qemu-user (toolchain/install-deps.sh)")
endif()
# The target's C library from the cross toolchain, the project's libraries
# from the sysroot.
set(CMAKE_CROSSCOMPILING_EMULATOR
    /usr/bin/env QEMU_LD_PREFIX=/usr/${HAND_CROSS_TRIPLET} LD_LIBRARY_PATH=${hand_sysroot_libs} ${HAND_QEMU})
