# SPDX-License-Identifier: GPL-3.0-or-later
# Install layout (GNUInstallDirs) and the Debian package (CPack, dependencies from shlibdeps).
# The docs go under the package's name, lower case as Debian and the man page spell it (GNUInstallDirs
# would use PROJECT_NAME).
set(CABLECELL_INSTALL_DOCDIR ${CMAKE_INSTALL_DATAROOTDIR}/doc/cablecell)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/linux/cablecell.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/cablecell.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/linux/cablecell-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME cablecell.xml)
# AppStream names the file after the component's id.
install(FILES ${PROJECT_SOURCE_DIR}/packaging/linux/cablecell.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo
        RENAME invalid.example.cablecell.metainfo.xml)
file(GLOB CABLECELL_INSTALLED_CELLS ${PROJECT_SOURCE_DIR}/resources/cells/*.json)
install(FILES ${CABLECELL_INSTALLED_CELLS} DESTINATION ${CMAKE_INSTALL_DATADIR}/cablecell/cells)
file(GLOB CABLECELL_INSTALLED_DOCS ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${CABLECELL_INSTALLED_DOCS} DESTINATION ${CABLECELL_INSTALL_DOCDIR})
# The guide's pictures beside it, so that its links work where it is installed.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/images DESTINATION ${CABLECELL_INSTALL_DOCDIR})
# The JSON Schemas of the cell file and of config.json (docs/schema/).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/schema DESTINATION ${CABLECELL_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.schema.json")
# GPL-3.0-or-later (LICENSE), in the machine-readable form Debian packages carry.
install(FILES ${PROJECT_SOURCE_DIR}/packaging/linux/copyright DESTINATION ${CABLECELL_INSTALL_DOCDIR})

# The man page is kept in the repository, written from the option tables by cablecell-docgen
# (app/CMakeLists.txt, target update-generated-files) and checked against them by a test: the
# build never runs the program it builds, so a cross build packages it too.
set(CABLECELL_MANPAGE ${PROJECT_BINARY_DIR}/cablecell.1)
configure_file(${PROJECT_SOURCE_DIR}/packaging/cablecell.1 ${CABLECELL_MANPAGE} COPYONLY)
# Debian installs man pages and its changelog compressed, without timestamps (gzip -n).
add_custom_command(OUTPUT ${CABLECELL_MANPAGE}.gz
  COMMAND gzip -9nc ${CABLECELL_MANPAGE} > ${CABLECELL_MANPAGE}.gz
  DEPENDS ${CABLECELL_MANPAGE} VERBATIM)
# A native package (no Debian revision in its version): changelog.gz.
set(CABLECELL_CHANGELOG ${PROJECT_BINARY_DIR}/changelog.gz)
add_custom_command(OUTPUT ${CABLECELL_CHANGELOG}
  COMMAND gzip -9nc ${PROJECT_SOURCE_DIR}/packaging/linux/changelog > ${CABLECELL_CHANGELOG}
  DEPENDS ${PROJECT_SOURCE_DIR}/packaging/linux/changelog VERBATIM)
add_custom_target(manpage ALL DEPENDS ${CABLECELL_MANPAGE}.gz ${CABLECELL_CHANGELOG})
install(FILES ${CABLECELL_MANPAGE}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${CABLECELL_CHANGELOG} DESTINATION ${CABLECELL_INSTALL_DOCDIR})
# Shell completion, where bash-completion and Debian's zsh look for it.
install(FILES ${PROJECT_SOURCE_DIR}/packaging/completion/cablecell.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME cablecell)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/completion/_cablecell
        DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions)

set(CPACK_PACKAGE_NAME "cablecell")
set(CPACK_PACKAGE_VENDOR "Cablecell developers")
set(CPACK_PACKAGE_CONTACT "Cablecell developers <cablecell@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "Cablecell designs workcells for large suspended cable-driven parallel robots
whose cable exit points ride in pairs on mobile bases along two overhead
bridge cranes. It computes the bounds on the reconfiguration parameters over a
discretised performance set (wrench feasibility and cable interference), the
offline optimum, online reconfiguration along a trajectory and the energy of
each, and exports controller packages. It has a Qt designer with a 3D view and
a command line, cablecell, for scripts.")
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
include(CPack)
