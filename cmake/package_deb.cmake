# The Debian package: `cpack -G DEB` (or `cmake --build build --target package`) in the build folder
# writes silo_<version>_amd64.deb holding what cmake/install.cmake installs, under /usr.
# Depends: the shared libraries silo links (VTK, HDF5, OSMesa, GLFW, libgomp, ...), found by
# dpkg-shlibdeps (dpkg-dev) from the binary itself, plus what it uses without linking: ffmpeg (exec'd
# for movie.mp4) and fonts-dejavu-core (the labels' font, read from /usr/share/fonts).
# Tested by tests/app/package_test.sh (ctest -L install); docs/packaging.md.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME silo)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_CONTACT "silo developers <silo-developers@example.org>")  # a placeholder address
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "in-situ visualization laboratory for granular silo flow (DEM)")
set(CPACK_PACKAGE_DESCRIPTION
    "silo runs a discrete-element simulation of soft spheres draining out of a quasi-2D silo, measures the pressure
waves that travel up the column while it runs (spacetime diagrams, a wave-front tracker, discharge, packing) and
draws velocity-coloured frames headless through OSMesa (PNG frames, an H.264 movie) or in a window. Scenes and
sweeps are in /usr/share/silo, the documentation in /usr/share/doc/silo.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # silo_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "ffmpeg, fonts-dejavu-core")
set(CPACK_STRIP_FILES ON)  # symbols are for the build tree; the package ships a stripped binary
include(CPack)
