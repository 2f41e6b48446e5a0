# CPack: the Debian package orientlab_VERSION_amd64.deb (scripts/package.sh builds it and runs lintian).
# Its dependencies are computed from the binaries by dpkg-shlibdeps, the loadable modules in lib/orientlab/
# included; what orientlab opens at run time without linking it is named by hand below.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME orientlab)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "orientlab maintainers <maintainers@users.noreply.orientlab.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "orientation representations, shown live and computed exactly")
# The long description (CPack puts the summary above it as the synopsis line).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "orientlab teaches orientation representation (rotation matrices, Euler angles,
axis-angle and quaternions) in a lecture hall: an interactive demo with a
lecture mode, an offscreen renderer for figures (PNG, animated GIF) and a
double-precision calculator for scripts (convert, interpolate, integrate,
compare).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # orientlab_VERSION_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)  # private modules, no public shared library
# dlopened, so dpkg-shlibdeps cannot see them: OSMesa (render's default back end), the demo's font.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "bash-completion")
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
include(CPack)
