# A Debian package of the command line (and, with the GUI, the application):
# `cmake --build --preset default --target package` writes houghfusion_<version>_amd64.deb.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME houghfusion)
set(CPACK_PACKAGE_VENDOR "HoughFusion")
set(CPACK_PACKAGE_CONTACT "HoughFusion developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Teach a robot a new object from RGB-D video: KinectFusion annotation, GPU Hough forests, live detection")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/presets DESTINATION share/houghfusion)
include(CPack)
