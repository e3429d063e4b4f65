# CPack: `cpack -G DEB` in a build tree makes vst_<version>_<arch>.deb (bin/vst, share/vst data,
# docs) whose Depends come from dpkg-shlibdeps on the binary, so it installs with `apt install
# ./vst_*.deb` on a clean Debian 12 and pulls in the runtime libraries it links.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "vst")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Visibility Simulation Tool: light, luminance and visibility in smoke-filled buildings")
set(CPACK_PACKAGE_DESCRIPTION "VST meshes a building's air volume, maps a fire CFD (FDS) smoke field onto it, solves light transport in object space (zone method, discrete ordinates) and projects the solution into calibrated images, illuminance grids and sign verdicts.")
set(CPACK_PACKAGE_CONTACT "VST developers <vst@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)
include(CPack)
