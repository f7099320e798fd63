# Installation layout and the Debian package for the prosthesis computer:
# binaries, models, a default configuration under /etc/handctl and a systemd
# unit that grants what a real-time process needs.
include(GNUInstallDirs)

install(DIRECTORY ${HAND_DATA_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/handctl/models
        COMPONENT controller)
install(FILES ${CMAKE_SOURCE_DIR}/firmware/config/handctl.yaml DESTINATION /etc/handctl
        COMPONENT controller)
install(FILES ${CMAKE_SOURCE_DIR}/toolchain/packaging/handctl.service
        DESTINATION /lib/systemd/system COMPONENT controller)

set(CPACK_PACKAGE_NAME handctl)
set(CPACK_PACKAGE_VENDOR "Interactive grasping hand project")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Interactive dexterous grasping controller for the Barrett hand")
set(CPACK_PACKAGE_CONTACT "hand-firmware@localhost")
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL OFF)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${CMAKE_SOURCE_DIR}/toolchain/packaging/conffiles)
if(HAND_DEB_ARCHITECTURE)
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${HAND_DEB_ARCHITECTURE})
endif()
# Runtime libraries of the target, named as Debian names them.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libode8, libccd2, libqhull-r8.0, libyaml-cpp0.7, liburdfdom-model3.0, libtinyxml2-9, libassimp5, libstdc++6")
include(CPack)
