# Installing and packaging: `cmake --install` puts the executable in bin/, the bundled hands,
# objects, environments, arms, samples, sample database and schema in share/graspwright/, and the
# desktop's entry, icon and MIME types where the desktop looks for them; `cpack` (in the build folder)
# makes a Debian package of the same, its dependencies found by dpkg-shlibdeps. Debian's triggers of
# shared-mime-info and desktop-file-utils register the MIME types and the entry when it installs.
include(GNUInstallDirs)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/ DESTINATION ${CMAKE_INSTALL_DATADIR}/graspwright
    PATTERN "*.in" EXCLUDE)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/graspwright.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/graspwright-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
    RENAME graspwright.xml)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/graspwright.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/graspwright)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/graspwright/docs)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME graspwright)
set(CPACK_PACKAGE_VENDOR "Graspwright")
set(CPACK_PACKAGE_CONTACT "Graspwright developers <graspwright@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "Graspwright builds grasp databases for robotic hands: load a hand (URDF), an object and an\n"
    "environment, pose a grasp with sliders, fingertip handles or input devices, refine it to force\n"
    "closure in a Bullet simulation, validate it with gravity along six directions and a parametric\n"
    "study, and keep it in a tree-structured, schema-validated XML database.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded at run time, not linked: the Qt platform plugins, Mesa's EGL and GL drivers, a font for the
# offscreen pictures.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libegl-mesa0, libgl1-mesa-dri, fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "spacenavd")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-numpy") # the graspwright Python module
set(CPACK_STRIP_FILES ON)
include(CPack)
